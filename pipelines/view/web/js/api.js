// The server's data (pipelines/view/view_server.hpp): JSON, and the binary mesh tiles and
// points (pipelines/view/browser_mesh.hpp says their layout).

export async function getJson(path) {
  const response = await fetch(path, { cache: 'no-store' });
  const body = await response.json();
  if (!response.ok) throw new Error(`${path}: ${body.error || response.status}`);
  return body;
}

const runQuery = (run) => `run=${encodeURIComponent(run)}`;

export const folder = () => getJson('/api/folder');
export const trajectory = (run) => getJson(`/api/trajectory?${runQuery(run)}`);
export const status = (run) => getJson(`/api/status?${runQuery(run)}`);
export const meshIndex = (run) => getJson(`/api/mesh?${runQuery(run)}`);

// One tile: {positions: Float32Array, error: Float32Array|null, indices: Uint32Array, stamp}.
export async function meshTile(run, lod, i) {
  const response = await fetch(`/api/mesh/tile?${runQuery(run)}&lod=${lod}&i=${i}`, { cache: 'no-store' });
  if (!response.ok) throw new Error(`mesh tile ${i}: HTTP ${response.status}`);
  const buffer = await response.arrayBuffer();
  const [vertices, triangles, hasError] = new Uint32Array(buffer, 0, 3);
  let offset = 12;
  const positions = new Float32Array(buffer, offset, vertices * 3);
  offset += vertices * 12;
  let error = null;
  if (hasError) {
    error = new Float32Array(buffer, offset, vertices);
    offset += vertices * 4;
  }
  const indices = new Uint32Array(buffer, offset, triangles * 3);
  return { positions, error, indices, stamp: response.headers.get('X-Mesh-Stamp') };
}

// The point map (map.ply), or null if the run has none.
export async function points(run) {
  const response = await fetch(`/api/points?${runQuery(run)}`, { cache: 'no-store' });
  if (!response.ok) throw new Error(`point map: HTTP ${response.status}`);
  const buffer = await response.arrayBuffer();
  const [count] = new Uint32Array(buffer, 0, 1);
  return count ? new Float32Array(buffer, 4, count * 3) : null;
}

// Frame `frame`'s scan in the map's frame, or null if the run has none to show (a run in
// progress: the server says why in X-No-Scan).
export async function scan(run, frame) {
  const response = await fetch(`/api/scan?${runQuery(run)}&frame=${frame}`, { cache: 'no-store' });
  if (!response.ok) throw new Error(`scan ${frame}: HTTP ${response.status}`);
  const buffer = await response.arrayBuffer();
  const [count] = new Uint32Array(buffer, 0, 1);
  return count ? new Float32Array(buffer, 4, count * 3) : null;
}
