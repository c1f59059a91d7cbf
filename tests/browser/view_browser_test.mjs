// ctest view_browser: `lidarmesh view` in a real browser, Debian's chromium driven headless by
// puppeteer-core (pipelines/view/web/node_modules, from scripts/install_deps.sh), WebGL drawn by
// SwiftShader. On a simulated 24-frame city run with ground truth:
//   - `lidarmesh run --live-mesh K` writes live_mesh.ply while it goes and changes no pose;
//   - a folder that is neither a run nor an experiment exits 2 with one clear message;
//   - the server binds 127.0.0.1 and refuses paths out of the folder ("..", encoded "..",
//     absolute, a symlink out), serving files inside;
//   - the page loads without console errors, draws the mesh (a measured share of the canvas)
//     in the error colours; frames per second while the camera turns are measured;
//   - a run in progress (its *.partial files and live_mesh.ply, written as `lidarmesh run
//     --live-mesh` does, in two steps) is followed: two screenshots differ, the trajectory grows,
//     and following stops when the run's files get their final names;
//   - a point map's run (no mesh) draws its points;
//   - an experiment folder: the table of its runs, two runs side by side, cameras linked.
// Exit 77 (ctest: skipped) with the reason when chromium or node_modules are missing.
//
//   node view_browser_test.mjs --lidarmesh BUILD/pipelines/lidarmesh --web pipelines/view/web
//       --config configs/realtime.yaml --work DIR [--screenshots DIR]
//   node view_browser_test.mjs --lidarmesh ... --web ... --measure RUN_DIR [--cold 1]  (load time, fps)
//   node view_browser_test.mjs --lidarmesh ... --web ... --follow RUN_DIR --screenshots DIR
//       (a run in progress: its frames, trajectory length and mesh every 5 s until it ends)
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { createRequire } from 'node:module';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const CHROMIUM = process.env.LIDARMESH_CHROMIUM || '/usr/bin/chromium';
const SKIP = 77;
const started = Date.now();
const failures = [];
let passed = 0;

function check(condition, message) {
  if (condition) {
    ++passed;
    console.log(`ok: ${message}`);
  } else {
    failures.push(message);
    console.log(`FAILED: ${message}`);
  }
}

if (!fs.existsSync(CHROMIUM)) {
  console.log(`SKIPPED: no chromium at ${CHROMIUM} (apt-get install chromium, or scripts/install_deps.sh)`);
  process.exit(SKIP);
}
let puppeteer;
try {
  puppeteer = createRequire(path.join(path.resolve(args.web), 'package.json'))('puppeteer-core');
} catch (error) {
  console.log(`SKIPPED: puppeteer-core is not in ${args.web}/node_modules (scripts/install_deps.sh runs npm ci there): ${error.message}`);
  process.exit(SKIP);
}

function run(command, expect = 0) {
  const result = spawnSync(command[0], command.slice(1), { encoding: 'utf8' });
  if (result.status !== expect) {
    throw new Error(`${command.join(' ')}: exit ${result.status}, expected ${expect}\n${result.stdout}${result.stderr}`);
  }
  return result;
}

// `lidarmesh view FOLDER --port 0`; resolves with {url, process} once it prints its address.
function startViewer(folder, extra = []) {
  const child = spawn(args.lidarmesh, ['view', folder, '--port', '0', ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
  return new Promise((resolve, reject) => {
    let out = '', err = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/at (http:\/\/\S+\/)/);
      if (m) resolve({ url: m[1], process: child });
    });
    child.stderr.on('data', (d) => { err += d; });
    child.on('exit', (code) => reject(new Error(`lidarmesh view ${folder} exited ${code}: ${err}`)));
  });
}

// A raw GET: the path goes out as written (fetch() would resolve "..").
function rawGet(url, rawPath) {
  const u = new URL(url);
  return new Promise((resolve, reject) => {
    const req = http.request({ host: u.hostname, port: u.port, path: rawPath, method: 'GET' }, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => resolve({ status: res.statusCode, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function launch() {
  return puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--ignore-gpu-blocklist', '--window-size=1200,800'],
    defaultViewport: { width: 1200, height: 800 },
  });
}

// A page on `url` whose console errors are collected; resolves once the page says it is ready.
async function open(browser, url) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`); });
  const t0 = Date.now();
  await page.goto(url, { waitUntil: 'load' });
  const ready = await page.evaluate(() => window.lidarmeshView.ready);
  const seconds = (Date.now() - t0) / 1000;
  // Then the fine level of the mesh, made by the server after the coarse one.
  await waitFor(page, () => window.lidarmeshView.meshIdle(), undefined, 60000);
  return { page, errors, ready, seconds, fineSeconds: (Date.now() - t0) / 1000 };
}

async function waitFor(page, predicate, arg, timeoutMs = 15000) {
  const end = Date.now() + timeoutMs;
  while (Date.now() < end) {
    if (await page.evaluate(predicate, arg)) return true;
    await sleep(100);
  }
  return false;
}

function writeAtomically(file, text) {
  fs.writeFileSync(`${file}.tmp`, text);
  fs.renameSync(`${file}.tmp`, file);
}

// --measure RUN: the time until the mesh is drawn and the frames per second while it turns.
// With --cold, the page is opened as soon as the server listens, as a user who starts the
// server and opens its page at once: cold_start_s runs from the server's start (the browser
// already up) until the mesh is drawn.
async function measure(runDir) {
  const browser = await launch();
  const spawned = Date.now();
  const viewer = await startViewer(runDir);
  let prepared = null;
  if (!args.cold) {
    const t0 = Date.now();
    await (await fetch(`${viewer.url}api/mesh`)).json();
    prepared = (Date.now() - t0) / 1000;
  }
  try {
    const opened = Date.now();
    const { page, errors, ready, seconds, fineSeconds } = await open(browser, viewer.url);
    const cold = args.cold ? (opened - spawned) / 1000 + seconds : null;
    const index = await (await fetch(`${viewer.url}api/mesh`)).json();
    const figures = await page.evaluate(() => ({
      load: window.lidarmeshView.loadSeconds, module: window.lidarmeshView.moduleSeconds,
      fine: window.lidarmeshView.triangles(0, 'fine'), coarse: window.lidarmeshView.triangles(0, 'coarse'),
      fpsFine: window.lidarmeshView.measureFps(30, 0, 'fine'), fpsCoarse: window.lidarmeshView.measureFps(60, 0, 'coarse'),
      stats: window.lidarmeshView.pixelStats(),
    }));
    const final = await (await fetch(`${viewer.url}api/mesh`)).json();
    await page.screenshot({ path: path.join(path.resolve(args.screenshots || '.'), 'measure.png') });
    console.log(JSON.stringify({ run: runDir, ready, errors, server_read_and_coarse_s: index.read_and_coarse_s,
      server_fine_s: final.fine_s, first_mesh_request_s: prepared, cold_start_s: cold, page_ready_s: seconds, page_load_s: figures.load, page_module_to_drawn_s: figures.module,
      fine_drawn_s: fineSeconds, input_triangles: index.input_triangles, coarse_triangles: figures.coarse,
      fine_triangles: figures.fine, fps_fine: figures.fpsFine, fps_coarse: figures.fpsCoarse,
      drawn_share: figures.stats.drawn, viewport: [figures.stats.width, figures.stats.height] }, null, 1));
  } finally {
    await browser.close();
    viewer.process.kill();
  }
}

// --follow RUN: what the page shows of a run in progress, every 5 s, until the run ends.
async function followRun(runDir) {
  const viewer = await startViewer(runDir);
  const browser = await launch();
  const shots = path.resolve(args.screenshots || '.');
  try {
    const { page, errors } = await open(browser, viewer.url);
    for (let i = 0; ; ++i) {
      const s = await page.evaluate(() => ({ frames: window.lidarmeshView.frames(),
        length: window.lidarmeshView.trajectoryLength(), triangles: window.lidarmeshView.triangles(),
        live: document.getElementById('live').textContent }));
      console.log(JSON.stringify({ t: i * 5, ...s }));
      await page.screenshot({ path: path.join(shots, `follow_${String(i).padStart(3, '0')}.png`) });
      if (!s.live) break;
      await sleep(5000);
    }
    console.log(`console errors: ${errors.length ? errors.join(' | ') : 'none'}`);
  } finally {
    await browser.close();
    viewer.process.kill();
  }
}

async function main() {
  if (args.measure) return measure(args.measure);
  if (args.follow) return followRun(args.follow);
  const work = path.resolve(args.work);
  fs.rmSync(work, { recursive: true, force: true });
  fs.mkdirSync(work, { recursive: true });
  const shots = args.screenshots ? path.resolve(args.screenshots) : work;
  fs.mkdirSync(shots, { recursive: true });
  const data = path.join(work, 'data'), runDir = path.join(work, 'run'), early = path.join(work, 'run8');
  run([args.lidarmesh, 'simulate', '--world', 'city', '--frames', '24', '--seed', '1', '--gt-range', '50', '--out', data]);
  run([args.lidarmesh, 'run', '--config', args.config, '--data', data, '--sequence', '00', '--out', runDir]);
  run([args.lidarmesh, 'run', '--config', args.config, '--data', data, '--sequence', '00', '--frames', '0:8', '--out', early]);
  // `lidarmesh run --live-mesh 4`: live_mesh.ply appears while the run goes, is gone at the
  // end, and the run's poses are those of the run without it, byte for byte.
  const liveRun = path.join(work, 'run_live_mesh');
  const child = spawn(args.lidarmesh, ['run', '--config', args.config, '--data', data, '--sequence', '00', '--out', liveRun, '--live-mesh', '4'], { stdio: 'ignore' });
  let sawLiveMesh = false;
  const exit = new Promise((resolve) => child.on('exit', resolve));
  let code = null;
  exit.then((c) => { code = c; });
  while (code === null) {
    sawLiveMesh ||= fs.existsSync(path.join(liveRun, 'live_mesh.ply')) && fs.existsSync(path.join(liveRun, 'poses.txt.partial'));
    await sleep(25);
  }
  check(code === 0 && sawLiveMesh && !fs.existsSync(path.join(liveRun, 'live_mesh.ply')) &&
    fs.readFileSync(path.join(liveRun, 'poses.txt'), 'utf8') === fs.readFileSync(path.join(runDir, 'poses.txt'), 'utf8'),
    `run --live-mesh 4: live_mesh.ply while it ran (${sawLiveMesh}), gone at the end, the same poses (exit ${code})`);
  console.log(`data and runs ready after ${((Date.now() - started) / 1000).toFixed(1)} s`);

  // A folder that is neither a run nor an experiment: exit 2, one line naming it.
  const refused = spawnSync(args.lidarmesh, ['view', data, '--port', '0'], { encoding: 'utf8' });
  check(refused.status === 2 && refused.stderr.includes(data) && refused.stderr.includes('neither a run folder') &&
    refused.stderr.trim().split('\n').length === 1, `view of a data folder exits 2 with one clear line (${refused.status}: ${refused.stderr.trim()})`);

  const browser = await launch();
  const viewers = [];
  try {
    // --- a finished run ---
    fs.symlinkSync('/etc/passwd', path.join(runDir, 'link_out'));
    const viewer = await startViewer(runDir);
    viewers.push(viewer);
    check(viewer.url.startsWith('http://127.0.0.1:'), `binds 127.0.0.1 by default (${viewer.url})`);
    for (const bad of ['/files/../../../../etc/passwd', '/files/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd',
      '/files/%252e%252e/%252e%252e/etc/passwd', '/files//etc/passwd', '/files/link_out',
      '/web/../../../../../etc/passwd', '/three/../../../../etc/passwd', '/api/trajectory?run=..',
      '/api/trajectory?run=%2e%2e']) {
      const r = await rawGet(viewer.url, bad);
      check(r.status === 404 && !r.body.includes('root:'), `refused: ${bad} (HTTP ${r.status})`);
    }
    const inside = await rawGet(viewer.url, '/files/run.json');
    check(inside.status === 200 && inside.body.includes('"num_frames"'), 'a file inside the folder is served');

    const { page, errors, ready } = await open(browser, viewer.url);
    check(ready === true, 'the page of a finished run gets ready');
    const stats = await page.evaluate(() => window.lidarmeshView.pixelStats());
    const colour = await page.evaluate(() => document.getElementById('colour').value);
    const legend = await page.evaluate(() => document.querySelector('.legend').textContent);
    check(colour === 'error' && legend.includes('distance to ground truth'), `coloured by distance to ground truth, with its legend (${colour}: ${legend})`);
    check(stats.drawn >= 0.10, `the mesh covers ${(100 * stats.drawn).toFixed(1)} % of the canvas (>= 10 %)`);
    check(stats.saturated >= 0.30, `${(100 * stats.saturated).toFixed(1)} % of the drawn pixels in the error colours (>= 30 %)`);
    await page.screenshot({ path: path.join(shots, 'view_run.png') });
    // Other colour modes and the slider work without errors.
    await page.select('#colour', 'height');
    await page.select('#colour', 'normal');
    await page.select('#colour', 'error');
    await page.evaluate(() => {
      const s = document.getElementById('slider');
      s.value = 10;
      s.dispatchEvent(new Event('input'));
    });
    await sleep(200);
    await waitFor(page, () => window.lidarmeshView.scanIdle());
    const scanPoints = await page.evaluate(() => window.lidarmeshView.scanPoints());
    check(scanPoints > 1000, `the scan at frame 10 is drawn (${scanPoints} points)`);
    const traj = await page.evaluate(() => ({ frames: window.lidarmeshView.frames(), length: window.lidarmeshView.trajectoryLength() }));
    check(traj.frames === 24 && traj.length > 5, `trajectory of ${traj.frames} frames, ${traj.length.toFixed(1)} m`);
    const fps = await page.evaluate(() => window.lidarmeshView.measureFps(20, 0, 'coarse'));
    const fineFps = await page.evaluate(() => window.lidarmeshView.measureFps(10, 0, 'fine'));
    const triangles = await page.evaluate(() => [window.lidarmeshView.triangles(0, 'coarse'), window.lidarmeshView.triangles(0, 'fine')]);
    console.log(`frames per second while turning: ${fps.toFixed(1)} moving (${triangles[0]} triangles), ${fineFps.toFixed(1)} still (${triangles[1]} triangles), SwiftShader`);
    check(fps > 2, `renders while turning (${fps.toFixed(1)} fps)`);
    check(errors.length === 0, `no console errors on the run's page (${errors.join(' | ')})`);
    await page.close();

    // --- a run in progress: the files `lidarmesh run --live-mesh` writes, in two steps ---
    const live = path.join(work, 'live');
    fs.mkdirSync(live);
    const poses = fs.readFileSync(path.join(runDir, 'poses.txt'), 'utf8').trim().split('\n');
    const timings = fs.readFileSync(path.join(runDir, 'timings.csv'), 'utf8').trim().split('\n');
    const step = (frames, mesh) => {
      writeAtomically(path.join(live, 'poses.txt.partial'), poses.slice(0, frames).join('\n') + '\n');
      writeAtomically(path.join(live, 'timings.csv.partial'), timings.slice(0, frames + 1).join('\n') + '\n');
      fs.copyFileSync(mesh, path.join(live, 'live_mesh.ply.tmp'));
      fs.renameSync(path.join(live, 'live_mesh.ply.tmp'), path.join(live, 'live_mesh.ply'));
    };
    step(8, path.join(early, 'mesh.ply'));
    // --data: the run in progress's data (its run.json, naming it, comes at the end).
    const liveViewer = await startViewer(live, ['--data', data, '--sequence', '00']);
    viewers.push(liveViewer);
    const l = await open(browser, liveViewer.url);
    check(l.ready === true, 'the page of a run in progress gets ready');
    const a = await l.page.evaluate(() => ({ frames: window.lidarmeshView.frames(), length: window.lidarmeshView.trajectoryLength(),
      live: document.getElementById('live').textContent, stats: window.lidarmeshView.pixelStats(), stamp: window.lidarmeshView.meshStamp() }));
    check(a.frames === 8 && a.live.includes('live'), `shows the run in progress at ${a.frames} frames, marked live`);
    const liveTruth = await l.page.evaluate(() => ({ colour: document.getElementById('colour').value,
      truth: window.lidarmeshView.views()[0].trajectory.ground_truth?.length ?? 0 }));
    check(liveTruth.colour === 'error' && liveTruth.truth === 24, `with --data, the run in progress has its ground truth: error colours, ${liveTruth.truth / 3} true positions`);
    const shotA = await l.page.screenshot({ path: path.join(work, 'live_a.png') });
    step(20, path.join(runDir, 'mesh.ply'));
    const grew = await waitFor(l.page, () => window.lidarmeshView.frames() === 20);
    await waitFor(l.page, (stamp) => window.lidarmeshView.meshStamp() !== stamp && window.lidarmeshView.meshIdle(), a.stamp, 30000);
    await sleep(300);
    const b = await l.page.evaluate(() => ({ frames: window.lidarmeshView.frames(), length: window.lidarmeshView.trajectoryLength(), stats: window.lidarmeshView.pixelStats() }));
    const shotB = await l.page.screenshot({ path: path.join(shots, 'view_live.png') });
    check(grew && b.length > a.length, `the trajectory grows as frames come: ${a.frames} -> ${b.frames} frames, ${a.length.toFixed(1)} -> ${b.length.toFixed(1)} m`);
    check(!shotA.equals(shotB) && Math.abs(b.stats.drawn - a.stats.drawn) > 0.005,
      `two screenshots a few frames apart differ (drawn ${(100 * a.stats.drawn).toFixed(1)} % -> ${(100 * b.stats.drawn).toFixed(1)} %)`);
    // The run ends: final names, live_mesh.ply gone, mesh.ply there.
    fs.copyFileSync(path.join(runDir, 'mesh.ply'), path.join(live, 'mesh.ply'));
    writeAtomically(path.join(live, 'poses.txt'), poses.join('\n') + '\n');
    fs.renameSync(path.join(live, 'timings.csv.partial'), path.join(live, 'timings.csv'));
    fs.rmSync(path.join(live, 'poses.txt.partial'));
    fs.rmSync(path.join(live, 'live_mesh.ply'));
    const ended = await waitFor(l.page, () => window.lidarmeshView.frames() === 24 && document.getElementById('live').textContent === '');
    check(ended, 'following ends with the run: all 24 frames, no longer marked live');
    check(l.errors.length === 0, `no console errors while following (${l.errors.join(' | ')})`);
    await l.page.close();

    // --- a point map (frame_to_map.yaml: map.ply, no mesh) ---
    const f2m = path.join(work, 'point_map');
    run([args.lidarmesh, 'run', '--config', path.join(path.dirname(args.config), 'frame_to_map.yaml'), '--data', data, '--sequence', '00', '--frames', '0:6', '--out', f2m]);
    const pmViewer = await startViewer(f2m);
    viewers.push(pmViewer);
    const pm = await open(browser, pmViewer.url);
    const pmStats = await pm.page.evaluate(() => window.lidarmeshView.pixelStats());
    check(pm.ready === true && pmStats.drawn > 0.03 && pm.errors.length === 0,
      `a point map's run: the points drawn (${(100 * pmStats.drawn).toFixed(1)} %), no console errors (${pm.errors.join(' | ')})`);
    await pm.page.close();

    // --- an experiment: two runs side by side, linked cameras ---
    const exp = path.join(work, 'experiment');
    fs.mkdirSync(path.join(exp, 'city'), { recursive: true });
    fs.cpSync(runDir, path.join(exp, 'city', 'realtime'), { recursive: true, verbatimSymlinks: true });
    fs.cpSync(early, path.join(exp, 'city', 'first8'), { recursive: true });
    fs.rmSync(path.join(exp, 'city', 'realtime', 'link_out'));
    const expViewer = await startViewer(exp);
    viewers.push(expViewer);
    const e = await open(browser, expViewer.url);
    check(e.ready === true, 'the page of an experiment gets ready');
    const rows = await e.page.evaluate(() => document.querySelectorAll('#runs tr[data-i]').length);
    check(rows === 2, `the table lists the experiment's ${rows} runs`);
    const both = await e.page.evaluate(() => [window.lidarmeshView.pixelStats(0), window.lidarmeshView.pixelStats(1)]);
    check(both[0].drawn > 0.05 && both[1].drawn > 0.05, `two runs side by side (${(100 * both[0].drawn).toFixed(1)} %, ${(100 * both[1].drawn).toFixed(1)} % drawn)`);
    const linked = await e.page.evaluate(() => {
      const [left, right] = window.lidarmeshView.views();
      left.camera.position.x += 5;
      left.controls.update();
      left.controls.dispatchEvent({ type: 'change' });
      return left.camera.position.distanceTo(right.camera.position);
    });
    check(linked < 1e-6, `the cameras are linked (${linked})`);
    await e.page.screenshot({ path: path.join(work, 'view_experiment.png') });
    check(e.errors.length === 0, `no console errors on the experiment's page (${e.errors.join(' | ')})`);
  } finally {
    await browser.close();
    for (const v of viewers) v.process.kill();
  }
  console.log(`view_browser: ${((Date.now() - started) / 1000).toFixed(1)} s`);
}

main().then(() => {
  console.log(`${passed} passed, ${failures.length} failed`);
  process.exit(failures.length ? 1 : 0);
}, (error) => {
  console.log(`FAILED: ${error.stack || error}`);
  console.log(`${passed} passed, ${failures.length + 1} failed`);
  process.exit(1);
});
