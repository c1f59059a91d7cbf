// The page: a run (mesh, trajectories, point map, frame slider, per-frame plot; following the
// run while it goes) or an experiment (the table of its runs, two of them side by side with
// linked cameras). window.lidarmeshView is what the browser test reads.
import * as api from './api.js';
import { SceneView } from './scene_view.js';
import { drawPlot } from './plot.js';

const $ = (id) => document.getElementById(id);
const state = { views: [], runs: [], frame: 0, traj: null, meshStamps: new Map(), meshLoads: 0, scanLoads: 0 };

// Errors go to the page (and the console, where the test sees them).
function fail(error) {
  $('error').textContent = String(error.message || error);
  console.error(String(error.stack || error));
}

// A run's mesh, tile by tile, each level drawn once its tiles are in: the coarse level at
// once, the fine one when the server has made it (polled; `fineDone` resolves then).
async function fetchTiles(run, lod, count) {
  const tiles = [];
  let next = 0;
  const worker = async () => {
    while (next < count) {
      const i = next++;
      tiles[i] = await api.meshTile(run, lod, i);
    }
  };
  // A few requests at a time.
  await Promise.all([worker(), worker(), worker(), worker()]);
  return tiles;
}

async function loadMesh(view, run) {
  const index = await api.meshIndex(run);
  if (!index.stamp || state.meshStamps.get(view) === index.stamp) return index;
  state.meshStamps.set(view, index.stamp);
  const stamp = index.stamp;
  ++state.meshLoads;
  try {
    view.setLevel('coarse', await fetchTiles(run, 'coarse', index.coarse.tiles), index.origin, stamp);
  } catch (error) {
    --state.meshLoads;
    throw error;
  }
  // The fine level in the background: the page is usable meanwhile.
  view.fine = (async () => {
    let i = index;
    while (!i.fine && !i.fine_error) {
      await new Promise((r) => setTimeout(r, 250));
      i = await api.meshIndex(run);
      if (i.stamp !== stamp) return; // replaced meanwhile: the next poll loads the new one
    }
    if (i.fine_error) throw new Error(`the fine mesh: ${i.fine_error}`);
    const tiles = await fetchTiles(run, 'fine', i.fine.tiles);
    if (state.meshStamps.get(view) === stamp) view.setLevel('fine', tiles, i.origin, stamp);
    if (state.index && state.index.stamp === stamp) state.index = i;
    if (state.traj) describe(null, state.traj);
  })().catch(fail).finally(() => { --state.meshLoads; });
  return index;
}

async function loadRun(view, run) {
  view.run = run;
  const traj = await api.trajectory(run);
  const index = await loadMesh(view, run);
  view.setTrajectory(traj);
  const pts = await api.points(run);
  if (pts) view.setPoints(pts, index.origin || [0, 0, 0]); // relative to the mesh origin, if any
  return { traj, index };
}

function setFrame(frame) {
  state.frame = frame;
  $('frame-label').textContent = frame;
  for (const view of state.views) view.setFrame(frame);
  drawPlot($('plot'), state.traj, frame);
  // The frame's scan, once the slider rests for a moment.
  clearTimeout(state.scanTimer);
  state.scanTimer = setTimeout(() => showScans(frame), 150);
}

async function showScans(frame) {
  ++state.scanLoads;
  try {
    await Promise.all(state.views.map(async (view) => {
      if (view.run === undefined || 3 * frame + 2 >= (view.trajectory?.estimate.length ?? 0)) return;
      const xyz = await api.scan(view.run, frame);
      if (state.frame === frame) view.setScan(xyz, view.meshOrigin || [0, 0, 0]);
    }));
  } catch (error) {
    fail(error);
  } finally {
    --state.scanLoads;
  }
}

function setupControls() {
  const colour = $('colour');
  const modes = [['height', 'height'], ['normal', 'normal']];
  if (state.views.some((v) => v.hasError)) modes.unshift(['error', 'distance to ground truth']);
  colour.innerHTML = modes.map(([v, t]) => `<option value="${v}">${t}</option>`).join('');
  colour.value = modes[0][0];
  for (const view of state.views) view.setColourMode(colour.value);
  colour.onchange = () => state.views.forEach((v) => v.setColourMode(colour.value));
  $('show-mesh').onchange = (e) => state.views.forEach((v) => v.setVisible('mesh', e.target.checked));
  $('show-points').onchange = (e) => state.views.forEach((v) => v.setVisible('points', e.target.checked));
  $('show-scan').onchange = (e) => state.views.forEach((v) => v.setVisible('scan', e.target.checked));
  $('show-gt').onchange = (e) => state.views.forEach((v) => v.setVisible('gt', e.target.checked));
  $('slider').oninput = (e) => setFrame(Number(e.target.value));
}

function showTrajectory(traj) {
  state.traj = traj;
  const last = Math.max(0, traj.frames - 1);
  const slider = $('slider');
  const atEnd = Number(slider.value) >= Number(slider.max);
  slider.max = last;
  if (atEnd) slider.value = last; // following a live run: stay at its newest frame
  setFrame(Number(slider.value));
}

function describe(index, traj) {
  if (index) state.index = index;
  index = state.index;
  const parts = [`${traj.frames} frames`];
  if (index && index.coarse) {
    const level = index.fine
      ? `${index.fine.triangles.toLocaleString()} triangles (decimated within ${index.max_error_m} m), ${index.coarse.triangles.toLocaleString()} while moving`
      : `${index.coarse.triangles.toLocaleString()} triangles (a ${index.coarse_cell_m} m grid; decimating…)`;
    parts.push(`mesh of ${index.input_triangles.toLocaleString()} triangles: ${level}`);
  }
  $('info').textContent = parts.join(', ');
  $('live').textContent = traj.live ? '● live' : '';
  $('live').className = traj.live ? 'live' : '';
}

// While the run writes, poll what it writes: new poses grow the trajectory, a new
// live_mesh.ply replaces the mesh. The mesh (decimated by the server, a second or more for a
// large one) loads on its own, so the trajectory keeps growing meanwhile.
function follow(view, run, traj0, primary = true) {
  let frames = traj0.frames, mesh = traj0.mesh;
  let busy = false, meshBusy = false;
  const refreshMesh = async () => {
    meshBusy = true;
    try {
      const index = await loadMesh(view, run);
      if (primary) describe(index, state.traj);
      ++window.lidarmeshView.updates;
    } catch (error) {
      fail(error);
    } finally {
      meshBusy = false;
    }
  };
  const timer = setInterval(async () => {
    if (busy) return;
    busy = true;
    try {
      const s = await api.status(run);
      if (s.frames !== frames || !s.live) {
        const traj = await api.trajectory(run);
        frames = s.frames;
        view.setTrajectory(traj);
        if (primary) {
          showTrajectory(traj);
          describe(null, traj);
        }
        ++window.lidarmeshView.updates;
      }
      if (s.mesh !== mesh && !meshBusy) {
        mesh = s.mesh;
        refreshMesh();
      }
      if (!s.live && !meshBusy && s.mesh === mesh) clearInterval(timer);
    } catch (error) {
      fail(error);
    } finally {
      busy = false;
    }
  }, 500);
}

async function showRun(run, name) {
  const box = document.createElement('div');
  box.className = 'view';
  $('views').appendChild(box);
  const view = new SceneView(box, name);
  state.views = [view];
  const { traj, index } = await loadRun(view, run);
  setupControls();
  showTrajectory(traj);
  describe(index, traj);
  if (traj.live) follow(view, run, traj);
}

function number(value, digits) {
  return typeof value === 'number' ? value.toFixed(digits) : '–';
}

// The experiment's runs as a table; clicking a row shows it on the left (or, with shift,
// on the right).
async function showExperiment(folder) {
  const runs = folder.runs;
  const table = $('runs');
  table.hidden = false;
  const rows = runs.map((r, i) => `<tr data-i="${i}"><td>${r.path}</td><td>${r.frames}</td>` +
    `<td>${number(r.metrics?.kitti_t_err_percent, 3)}</td><td>${number(r.metrics?.ate_rmse_m, 3)}</td>` +
    `<td>${number(r.mean_hz, 1)}</td><td>${r.peak_rss_bytes ? (r.peak_rss_bytes / 2 ** 20).toFixed(0) : '–'}</td>` +
    `<td>${r.live ? 'running' : r.mesh ? 'mesh' : ''}</td></tr>`);
  table.innerHTML = '<table><tr><th>run (click: left, shift-click: right)</th><th>frames</th>' +
    '<th>t_err %</th><th>ATE m</th><th>Hz</th><th>peak RSS MiB</th><th></th></tr>' + rows.join('') + '</table>';
  const boxes = [0, 1].map(() => {
    const box = document.createElement('div');
    box.className = 'view';
    $('views').appendChild(box);
    return box;
  });
  const chosen = [0, Math.min(1, runs.length - 1)];
  const show = async () => {
    for (const box of boxes) box.innerHTML = '';
    state.meshStamps.clear();
    const views = chosen.map((i, side) => new SceneView(boxes[side], runs[i].path));
    views[0].linkCamera(views[1]);
    // One scene frame for both (the left run's mesh origin), so that linked cameras look at
    // the same place.
    const left = await api.meshIndex(runs[chosen[0]].path);
    for (const view of views) view.setOrigin(left.origin || [0, 0, 0]);
    state.views = views;
    const loaded = await Promise.all(views.map((v, side) => loadRun(v, runs[chosen[side]].path)));
    // One camera for both: the left run's framing.
    views[1].camera.position.copy(views[0].camera.position);
    views[1].controls.target.copy(views[0].controls.target);
    views[1].controls.update();
    setupControls();
    showTrajectory(loaded[0].traj);
    describe(loaded[0].index, loaded[0].traj);
    // Runs still going are followed; the left one drives the slider and the plot.
    loaded.forEach(({ traj }, side) => {
      if (traj.live) follow(views[side], runs[chosen[side]].path, traj, side === 0);
    });
    table.querySelectorAll('tr[data-i]').forEach((tr) => {
      const i = Number(tr.dataset.i);
      tr.className = i === chosen[0] ? 'left' : i === chosen[1] ? 'right' : '';
    });
    ++window.lidarmeshView.updates;
  };
  table.onclick = (e) => {
    const tr = e.target.closest('tr[data-i]');
    if (!tr) return;
    chosen[e.shiftKey ? 1 : 0] = Number(tr.dataset.i);
    show().catch(fail);
  };
  await show();
}

window.lidarmeshView = {
  updates: 0,
  views: () => state.views,
  frames: () => state.traj?.frames ?? 0,
  trajectoryLength: () => state.views[0]?.trajectoryLength() ?? 0,
  pixelStats: (i = 0) => state.views[i].pixelStats(),
  measureFps: (frames, i = 0, level) => state.views[i].measureFps(frames, level),
  triangles: (i = 0, level) => state.views[i].triangleCount(level),
  meshStamp: (i = 0) => state.views[i].meshStamp,
  scanPoints: (i = 0) => state.views[i].scan ? state.views[i].scan.geometry.attributes.position.count : 0,
  scanIdle: () => state.scanLoads === 0,
  // True once no mesh is loading and every view that has a mesh draws its fine level.
  meshIdle: () => state.meshLoads === 0 && state.views.every((v) => !v.levels.coarse.length || v.levels.fine.length),
};

async function start() {
  const t0 = performance.now();
  const folder = await api.folder();
  $('title').textContent = `lidarmesh view: ${folder.name}`;
  document.title = `lidarmesh view: ${folder.name}`;
  if (folder.kind === 'run') await showRun('', folder.name);
  else await showExperiment(folder);
  // Settle: the first frame with everything drawn.
  await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  // From the navigation's start (performance.now()'s origin), and from this module's.
  window.lidarmeshView.loadSeconds = performance.now() / 1000;
  window.lidarmeshView.moduleSeconds = (performance.now() - t0) / 1000;
  window.lidarmeshView.kind = folder.kind;
}

window.lidarmeshView.ready = start().then(() => true, (error) => {
  fail(error);
  return false;
});
