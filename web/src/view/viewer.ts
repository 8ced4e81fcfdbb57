/**
 * The 3D view: a three.js scene with orbit controls, a floor grid, sky/ground and key lights,
 * sRGB output, and framing of whatever object is shown. Later layers (skeleton overlay, weight
 * heat map) add to `overlay` or restyle `object` and call requestRender().
 *
 * Renders on demand, not every frame: a frame is drawn when something changed (camera moved,
 * object set, resize), so an idle page costs no CPU, and headless tests stay fast.
 */
import {
  Box3, Color, DirectionalLight, GridHelper, Group, HemisphereLight, Object3D, PerspectiveCamera, Scene,
  SRGBColorSpace, Sphere, Vector3, WebGLRenderer, type Material, type Texture,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const BACKGROUND = 0x1d2128;
const GRID_MAJOR = 0x3b424e;
const GRID_MINOR = 0x2a2f38;
/** Where the camera looks from, relative to the object's centre: front (+z), a little right and above. */
const VIEW_DIRECTION = new Vector3(0.35, 0.3, 1).normalize();
/** Room around the object when framed (1 = bounding sphere touches the view's edge). */
const FRAME_MARGIN = 1.0;

export class Viewer {
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(35, 1, 0.01, 1000);
  readonly renderer: WebGLRenderer;
  readonly controls: OrbitControls;
  /** Drawn with the object (skeleton, joints); cleared by nobody but its owner. */
  readonly overlay = new Group();
  private current: Object3D | null = null;
  private grid: GridHelper | null = null;
  private frameRequested = 0;
  private readonly resizeObserver: ResizeObserver;

  constructor(private readonly container: HTMLElement) {
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.outputColorSpace = SRGBColorSpace;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.domElement.classList.add('viewer-canvas');
    container.appendChild(this.renderer.domElement);

    this.scene.background = new Color(BACKGROUND);
    this.scene.add(new HemisphereLight(0xf2f5ff, 0x3a3430, 1.6));
    // The key light rides with the camera, so the side being looked at is always lit.
    const key = new DirectionalLight(0xffffff, 2.2);
    key.position.set(1, 1.5, 1);
    key.target.position.set(0, 0, -1);
    this.camera.add(key, key.target);
    this.scene.add(this.camera, this.overlay);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.controls.addEventListener('change', () => this.requestRender());

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
    this.frameSphere(new Sphere(new Vector3(0, 1, 0), 1));
  }

  /** The object shown now, or null. */
  get object(): Object3D | null {
    return this.current;
  }

  /**
   * Shows `object` in place of the current one (which is removed and its GPU resources freed),
   * sizes the grid to it and frames it. Pass null to clear.
   */
  setObject(object: Object3D | null): void {
    if (this.current) {
      this.scene.remove(this.current);
      disposeObject(this.current);
    }
    this.current = object;
    if (object) this.scene.add(object);
    this.updateGrid();
    this.frame();
  }

  /** Points the camera at the whole object, from the front, at a distance that fits it. */
  frame(): void {
    const sphere = this.boundingSphere();
    this.frameSphere(sphere ?? new Sphere(new Vector3(0, 1, 0), 1));
  }

  /** Asks for a frame on the next animation frame; cheap to call often. */
  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = requestAnimationFrame(() => {
      this.frameRequested = 0;
      this.renderNow();
    });
  }

  /** Draws a frame now (e.g. before a screenshot or a state change others wait on). */
  renderNow(): void {
    // With damping, the controls keep moving for a few frames after the pointer stops.
    if (this.controls.update()) this.requestRender();
    this.renderer.render(this.scene, this.camera);
  }

  dispose(): void {
    cancelAnimationFrame(this.frameRequested);
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.setObject(null);
    this.grid?.dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }

  private boundingSphere(): Sphere | null {
    if (!this.current) return null;
    this.current.updateWorldMatrix(true, true);
    const box = new Box3().setFromObject(this.current);
    if (box.isEmpty()) return null;
    const sphere = box.getBoundingSphere(new Sphere());
    if (!(sphere.radius > 0) || !Number.isFinite(sphere.radius)) sphere.radius = 1;
    return sphere;
  }

  private frameSphere(sphere: Sphere): void {
    const vertical = (this.camera.fov * Math.PI) / 180;
    const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * this.camera.aspect);
    const distance = (FRAME_MARGIN * sphere.radius) / Math.sin(Math.min(vertical, horizontal) / 2);
    this.camera.position.copy(sphere.center).addScaledVector(VIEW_DIRECTION, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.minDistance = sphere.radius * 0.05;
    this.controls.maxDistance = distance * 20;
    this.controls.update();
    this.requestRender();
  }

  /** A floor grid under the object, a round size a few times its footprint. */
  private updateGrid(): void {
    if (this.grid) {
      this.scene.remove(this.grid);
      this.grid.dispose();
    }
    const box = this.current ? new Box3().setFromObject(this.current) : new Box3();
    const extent = box.isEmpty() ? 2 : Math.max(box.max.x - box.min.x, box.max.z - box.min.z, box.max.y - box.min.y);
    const step = 10 ** Math.floor(Math.log10(extent / 4 || 1));
    const size = Math.ceil((extent * 2.5) / step) * step;
    this.grid = new GridHelper(size, Math.round(size / step), GRID_MAJOR, GRID_MINOR);
    const center = box.isEmpty() ? new Vector3() : box.getCenter(new Vector3());
    this.grid.position.set(center.x, box.isEmpty() ? 0 : box.min.y, center.z);
    this.scene.add(this.grid);
  }

  private resize(): void {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }
}

/** Frees the GPU copies of an object's geometries, materials and textures. */
export function disposeObject(root: Object3D): void {
  root.traverse((node) => {
    const mesh = node as Object3D & { geometry?: { dispose(): void }; material?: Material | Material[] };
    mesh.geometry?.dispose();
    const materials = Array.isArray(mesh.material) ? mesh.material : mesh.material ? [mesh.material] : [];
    for (const material of materials) {
      for (const value of Object.values(material)) {
        if ((value as Texture | null)?.isTexture) (value as Texture).dispose();
      }
      material.dispose();
    }
  });
}
