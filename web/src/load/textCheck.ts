/** Text-format sanity checks, so random bytes named .obj fail with a message, not 10,000 warnings. */

/** True when the first 64 KiB look like text: almost no control bytes other than tab, CR, LF. */
export function looksLikeText(data: ArrayBuffer): boolean {
  const bytes = new Uint8Array(data, 0, Math.min(data.byteLength, 65536));
  let control = 0;
  for (const b of bytes) {
    if (b < 9 || (b > 13 && b < 32) || b === 127) control++;
  }
  return control <= bytes.length * 0.01;
}

export function decodeText(data: ArrayBuffer): string {
  return new TextDecoder().decode(data);
}
