/**
 * The page scripts/gallery.ts screenshots: one contact sheet, a grid of characters, each a pair of
 * square canvases (ours, the reference) over its caption. The page's module imports three.js (served
 * from node_modules by the script) and offers window.drawCell: one WebGL renderer draws the mesh
 * (flat grey, orthographic, already in pixels), copied into both canvases, and the skeletons are
 * drawn over it in 2D (bones as lines, joints as dots, the root ringed, what a finding names in red).
 */

/** One skeleton, in the thumbnail's pixels (x from the left, y up from the bottom). */
export interface PanelDraw {
  canvas: string;
  label: string;
  colour: string;
  joints: number[];
  parents: number[];
  root: number;
  flaggedJoints: number[];
  flaggedBones: number[];
}

/** One character: its mesh in pixels (x, y up, depth) and its two panels. */
export interface CellDraw {
  positions: number[];
  faces: number[];
  panels: PanelDraw[];
}

export const OURS_COLOUR = '#1565c0';
export const REFERENCE_COLOUR = '#2e7d32';
export const FLAGGED_COLOUR = '#e53935';

export interface SheetCell {
  id: string;
  captions: string[];
}

const escapeHtml = (s: string) => s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]!);

/** The sheet's HTML: `columns` pairs a row, thumbnails of `size` pixels; three.js at /three/three.module.js. */
export function sheetHtml(title: string, cells: SheetCell[], size: number, columns: number): string {
  const cellHtml = cells.map((c) => {
    const [name, ...rest] = c.captions;
    return `<div class="cell"><div class="pair"><canvas id="${c.id}-ours" width="${size}" height="${size}"></canvas>` +
      `<canvas id="${c.id}-ref" width="${size}" height="${size}"></canvas></div>` +
      `<div class="name">${escapeHtml(name ?? '')}</div>${rest.map((l) => `<div class="line">${escapeHtml(l)}</div>`).join('')}</div>`;
  }).join('\n');
  return `<!doctype html><html><head><meta charset="utf-8"><title>${escapeHtml(title)}</title>
<script type="importmap">{"imports":{"three":"/three/three.module.js"}}</script>
<style>
  body { margin: 0; background: #fff; font: 11px/1.3 "DejaVu Sans", "Liberation Sans", sans-serif; color: #222; }
  #sheet { display: inline-grid; grid-template-columns: repeat(${columns}, ${2 * size + 2}px); gap: 10px 14px; padding: 10px; background: #fff; }
  .pair { display: flex; gap: 2px; }
  canvas { display: block; background: #fff; outline: 1px solid #ddd; }
  .name { font-weight: bold; margin-top: 3px; }
  .line { color: #444; overflow-wrap: anywhere; }
  h1 { font-size: 13px; margin: 0 0 2px; grid-column: 1 / -1; }
</style></head><body><div id="sheet"><h1>${escapeHtml(title)}</h1>
${cellHtml}
</div>
<script type="module">${PAGE_MODULE.replaceAll('SIZE', String(size)).replaceAll('FLAGGED', JSON.stringify(FLAGGED_COLOUR))}</script>
</body></html>`;
}

// In the page (plain JS): SIZE and FLAGGED are filled in by sheetHtml.
const PAGE_MODULE = String.raw`
import * as THREE from 'three';
const size = SIZE;
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(size, size, false);
renderer.setClearColor(0xffffff, 1);
const camera = new THREE.OrthographicCamera(0, size, size, 0, 1, 20 * size);
camera.position.set(0, 0, 10 * size);
const scene = new THREE.Scene();
scene.add(new THREE.AmbientLight(0xffffff, 1.6));
const light = new THREE.DirectionalLight(0xffffff, 1.8);
light.position.set(-0.4, 0.6, 1);
scene.add(light);
const material = new THREE.MeshLambertMaterial({ color: 0xa8a8a8, flatShading: true, side: THREE.DoubleSide });

function drawSkeleton(ctx, p) {
  const at = (j) => [p.joints[3 * j], size - p.joints[3 * j + 1]];
  const flaggedBones = new Set(p.flaggedBones), flaggedJoints = new Set(p.flaggedJoints);
  ctx.lineCap = 'round';
  for (const pass of [false, true]) {
    ctx.strokeStyle = pass ? FLAGGED : p.colour;
    ctx.lineWidth = pass ? 2.2 : 1.6;
    ctx.beginPath();
    p.parents.forEach((parent, j) => {
      if (parent < 0 || flaggedBones.has(j) !== pass) return;
      const [x0, y0] = at(parent), [x1, y1] = at(j);
      ctx.moveTo(x0, y0);
      ctx.lineTo(x1, y1);
    });
    ctx.stroke();
  }
  for (let j = 0; j < p.parents.length; j++) {
    const [x, y] = at(j);
    const hit = flaggedJoints.has(j);
    ctx.beginPath();
    ctx.arc(x, y, hit ? 3 : 2.4, 0, 2 * Math.PI);
    ctx.fillStyle = hit ? FLAGGED : p.colour;
    ctx.fill();
    ctx.lineWidth = 0.8;
    ctx.strokeStyle = '#fff';
    ctx.stroke();
  }
  if (p.root >= 0 && p.root < p.parents.length) {
    const [x, y] = at(p.root);
    ctx.beginPath();
    ctx.arc(x, y, 5, 0, 2 * Math.PI);
    ctx.lineWidth = 1.4;
    ctx.strokeStyle = '#000';
    ctx.stroke();
  }
  ctx.font = '10px "DejaVu Sans", sans-serif';
  ctx.fillStyle = p.colour;
  ctx.fillText(p.label, 4, 12);
}

window.drawCell = (cell) => {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(cell.positions, 3));
  geometry.setIndex(cell.faces);
  const mesh = new THREE.Mesh(geometry, material);
  scene.add(mesh);
  renderer.render(scene, camera);
  scene.remove(mesh);
  geometry.dispose();
  for (const p of cell.panels) {
    const ctx = document.getElementById(p.canvas).getContext('2d');
    ctx.drawImage(renderer.domElement, 0, 0);
    drawSkeleton(ctx, p);
  }
};
window.galleryReady = true;
`;
