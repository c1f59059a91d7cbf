// One 3-D view of a run: its mesh (tiles added as they arrive), the estimated and the
// ground-truth trajectory, the point map, a marker at the chosen frame. Drawn on demand
// (when something changes or the camera moves), not in a loop, so an idle page costs nothing.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { turbo, drawLegend } from './colours.js';

export const BACKGROUND = 0x101418;
const ERROR_SCALE_M = 0.10; // error colours saturate at 10 cm (render_mesh_errors.py's 3 cm is mid-scale); the server caps errors there (browser_mesh.hpp, kErrorCap)

export class SceneView {
  constructor(container, caption) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(BACKGROUND);
    container.appendChild(this.renderer.domElement);
    const label = document.createElement('div');
    label.className = 'caption';
    label.textContent = caption;
    container.appendChild(label);
    this.legend = document.createElement('div');
    this.legend.className = 'legend';
    container.appendChild(this.legend);

    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(0.3, 0.5, 1);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.1, 5000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.addEventListener('start', () => {
      this.moving = true;
      this.updateLevel();
    });
    this.controls.addEventListener('end', () => {
      this.moving = false;
      this.updateLevel();
      this.requestRender();
    });

    this.meshGroup = new THREE.Group();
    this.groups = { coarse: new THREE.Group(), fine: new THREE.Group() };
    this.meshGroup.add(this.groups.coarse, this.groups.fine);
    this.levels = { coarse: [], fine: [] };
    this.moving = false;
    this.scene.add(this.meshGroup);
    this.material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.origin = null; // the mesh's origin (server coordinates), set once
    this.colourMode = 'height';
    this.hasError = false;
    this.trajectory = null;
    this.framed = false;
    this.renderPending = false;
    this.renders = 0;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.renderPending) return;
    this.renderPending = true;
    requestAnimationFrame(() => {
      this.renderPending = false;
      this.render();
    });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    ++this.renders;
  }

  setOrigin(origin) {
    if (!this.origin) this.origin = origin;
  }

  // Every tile of both levels (for colouring); `drawn` is the level on screen.
  get tiles() {
    return [...this.levels.coarse, ...this.levels.fine];
  }

  get drawnLevel() {
    return this.levels.fine.length && !this.moving && this.forced !== 'coarse' ? 'fine' : 'coarse';
  }

  // Shows the coarse level while the camera moves, the fine one (once there) when it stops.
  updateLevel() {
    const fine = this.drawnLevel === 'fine';
    this.groups.fine.visible = fine;
    this.groups.coarse.visible = !fine;
  }

  // The tiles (api.js meshTile) of one level of the mesh `stamp`, replacing that level (and,
  // for a new stamp, the other one too); positions relative to `tileOrigin`.
  setLevel(lod, tiles, tileOrigin, stamp) {
    this.setOrigin(tileOrigin);
    this.meshOrigin = tileOrigin; // what the server's points and scans are relative to
    const drop = (level) => {
      for (const tile of this.levels[level]) {
        this.groups[level].remove(tile);
        tile.geometry.dispose();
      }
      this.levels[level] = [];
    };
    if (stamp !== this.meshStamp) {
      drop('coarse');
      drop('fine');
      this.meshStamp = stamp;
    }
    drop(lod);
    for (const tile of tiles) {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(tile.positions, 3));
      geometry.setIndex(new THREE.BufferAttribute(tile.indices, 1));
      geometry.computeVertexNormals();
      geometry.computeBoundingBox();
      geometry.userData.error = tile.error;
      geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(tile.positions.length), 3));
      const mesh = new THREE.Mesh(geometry, this.material);
      mesh.position.set(...tileOrigin.map((v, a) => v - this.origin[a]));
      this.groups[lod].add(mesh);
      this.levels[lod].push(mesh);
      if (tile.error) this.hasError = true;
    }
    if (lod === 'coarse') this.heightRange = null;
    this.recolour(lod);
    this.updateLevel();
    if (!this.framed) this.frameAll();
  }

  // Colours of every tile for the current mode, the legend with them.
  recolour(level) {
    let mode;
    if (this.colourMode === 'error' && this.hasError) {
      mode = { title: 'distance to ground truth', min: 0, max: ERROR_SCALE_M, unit: 'm', clipped: true };
    } else if (this.colourMode === 'normal') {
      mode = { title: 'normal (rgb = (n + 1) / 2)', normal: true };
    } else {
      const [lo, hi] = this.meshHeightRange();
      mode = { title: 'height', min: lo, max: hi, unit: 'm', digits: 1 };
    }
    for (const tile of level ? this.levels[level] : this.tiles) {
      const g = tile.geometry;
      const colour = g.attributes.color.array, p = g.attributes.position.array;
      const n = g.attributes.normal.array, error = g.userData.error;
      const z0 = tile.position.z;
      for (let v = 0; v < colour.length / 3; ++v) {
        let c;
        if (mode.normal) c = [(n[3 * v] + 1) / 2, (n[3 * v + 1] + 1) / 2, (n[3 * v + 2] + 1) / 2];
        else if (mode.title === 'height') c = turbo((p[3 * v + 2] + z0 - mode.min) / (mode.max - mode.min || 1));
        else c = error ? turbo(error[v] / ERROR_SCALE_M) : [0.5, 0.5, 0.5];
        colour.set(c, 3 * v);
      }
      g.attributes.color.needsUpdate = true;
    }
    // A point map (a run without a mesh) by height; in the other modes, a neutral grey.
    if (this.points && !level) {
      const colour = this.points.geometry.attributes.color.array;
      const p = this.points.geometry.attributes.position.array;
      for (let v = 0; v < colour.length / 3; ++v) {
        const c = mode.title === 'height' ? turbo((p[3 * v + 2] - mode.min) / (mode.max - mode.min || 1)) : [0.7, 0.75, 0.8];
        colour.set(c, 3 * v);
      }
      this.points.geometry.attributes.color.needsUpdate = true;
    }
    drawLegend(this.legend, mode);
    this.legendMode = mode;
    this.requestRender();
  }

  meshHeightRange() {
    if (this.heightRange) return this.heightRange;
    // The 2nd and 98th percentile of the vertex heights: a few specks do not flatten the scale.
    const z = [];
    for (const tile of this.levels.coarse) {
      const p = tile.geometry.attributes.position.array;
      for (let i = 2; i < p.length; i += 3 * 7) z.push(p[i] + tile.position.z);
    }
    if (!z.length && this.points) {
      const p = this.points.geometry.attributes.position.array;
      for (let i = 2; i < p.length; i += 3 * 7) z.push(p[i]);
    }
    if (!z.length) return [0, 1];
    z.sort((a, b) => a - b);
    this.heightRange = [z[Math.floor(z.length * 0.02)], z[Math.floor(z.length * 0.98)]];
    return this.heightRange;
  }

  setColourMode(mode) {
    this.colourMode = mode;
    this.recolour();
  }

  // traj: the server's runTrajectory JSON. The trajectory's origin is the mesh's if known,
  // else its first pose.
  setTrajectory(traj) {
    this.trajectory = traj;
    if (!this.origin && traj.estimate.length) this.origin = traj.estimate.slice(0, 3).map(Math.round);
    const o = this.origin || [0, 0, 0];
    // A line and its poses as dots a few pixels wide (WebGL lines are one pixel wide).
    const line = (xyz, colour, old, size, order) => {
      if (old) {
        this.scene.remove(old);
        old.traverse((o) => o.geometry && o.geometry.dispose());
      }
      if (!xyz || xyz.length < 6) return null;
      const p = new Float32Array(xyz.length);
      for (let i = 0; i < xyz.length; ++i) p[i] = xyz[i] - o[i % 3];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(p, 3));
      const group = new THREE.Group();
      const l = new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour, depthTest: false }));
      const dots = new THREE.Points(g, new THREE.PointsMaterial({ color: colour, size, sizeAttenuation: false, depthTest: false }));
      l.renderOrder = dots.renderOrder = order;
      group.add(l, dots);
      this.scene.add(group);
      return group;
    };
    // The ground truth under the estimate, its dots larger: where they part, both show.
    this.truthLine = line(traj.ground_truth, 0x4dff88, this.truthLine, 7, 1);
    this.estimateLine = line(traj.estimate, 0xffe14d, this.estimateLine, 4, 2);
    if (this.truthLine) this.truthLine.visible = this.showTruth !== false;
    if (!this.marker) {
      this.marker = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 8),
        new THREE.MeshBasicMaterial({ color: 0xff4d4d, depthTest: false }));
      this.marker.renderOrder = 3;
      this.scene.add(this.marker);
    }
    if (!this.framed && !this.tiles.length) this.frameAll();
    this.requestRender();
  }

  setFrame(frame) {
    const e = this.trajectory?.estimate;
    if (!e || !this.marker || 3 * frame + 2 >= e.length) return;
    const o = this.origin || [0, 0, 0];
    this.marker.position.set(e[3 * frame] - o[0], e[3 * frame + 1] - o[1], e[3 * frame + 2] - o[2]);
    this.requestRender();
  }

  // The estimated trajectory's length [m], as drawn.
  trajectoryLength() {
    const e = this.trajectory?.estimate || [];
    let length = 0;
    for (let i = 3; i + 2 < e.length; i += 3) {
      length += Math.hypot(e[i] - e[i - 3], e[i + 1] - e[i - 2], e[i + 2] - e[i - 1]);
    }
    return length;
  }

  setPoints(xyz, pointsOrigin) {
    this.setOrigin(pointsOrigin);
    const p = new Float32Array(xyz.length);
    for (let i = 0; i < xyz.length; ++i) p[i] = xyz[i] + pointsOrigin[i % 3] - this.origin[i % 3];
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(p.length).fill(0.7), 3));
    this.points = new THREE.Points(g, new THREE.PointsMaterial({ vertexColors: true, size: 0.08 }));
    this.scene.add(this.points);
    this.heightRange = null;
    this.recolour();
    if (!this.framed) this.frameAll();
    this.requestRender();
  }

  // The scan at the slider's frame (api.js scan), replacing the one before; null clears it.
  setScan(xyz, scanOrigin) {
    if (this.scan) {
      this.scene.remove(this.scan);
      this.scan.geometry.dispose();
      this.scan = null;
    }
    if (xyz) {
      const o = this.origin || scanOrigin;
      const p = new Float32Array(xyz.length);
      for (let i = 0; i < xyz.length; ++i) p[i] = xyz[i] + scanOrigin[i % 3] - o[i % 3];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(p, 3));
      this.scan = new THREE.Points(g, new THREE.PointsMaterial({ color: 0xf4f4f4, size: 1.5, sizeAttenuation: false }));
      this.scan.renderOrder = 1;
      this.scan.visible = this.showScan !== false;
      this.scene.add(this.scan);
    }
    this.requestRender();
  }

  setVisible(what, visible) {
    if (what === 'scan') {
      this.showScan = visible;
      if (this.scan) this.scan.visible = visible;
    }
    if (what === 'mesh') this.meshGroup.visible = visible;
    if (what === 'points' && this.points) this.points.visible = visible;
    if (what === 'gt') {
      this.showTruth = visible;
      if (this.truthLine) this.truthLine.visible = visible;
    }
    this.requestRender();
  }

  // An oblique view of what was mapped, from the south-west, above: the 2nd to 98th
  // percentile of the mesh's vertices (far specks of the sensor's long range do not shrink
  // the view) and the trajectory.
  frameAll() {
    const box = new THREE.Box3();
    const xyz = [[], [], []];
    for (const tile of this.levels.coarse) {
      const p = tile.geometry.attributes.position.array;
      for (let i = 0; i + 2 < p.length; i += 3 * 5) {
        for (let a = 0; a < 3; ++a) xyz[a].push(p[i + a] + tile.position.getComponent(a));
      }
    }
    if (this.points && !xyz[0].length) {
      const p = this.points.geometry.attributes.position.array;
      for (let i = 0; i + 2 < p.length; i += 3 * 5) for (let a = 0; a < 3; ++a) xyz[a].push(p[i + a]);
    }
    if (xyz[0].length) {
      const lo = [], hi = [];
      for (let a = 0; a < 3; ++a) {
        xyz[a].sort((u, v) => u - v);
        lo.push(xyz[a][Math.floor(xyz[a].length * 0.02)]);
        hi.push(xyz[a][Math.floor(xyz[a].length * 0.98)]);
      }
      box.set(new THREE.Vector3(...lo), new THREE.Vector3(...hi));
    }
    if (this.estimateLine) box.expandByObject(this.estimateLine);
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length() || 10;
    this.controls.target.copy(centre);
    this.camera.position.set(centre.x - 0.25 * size, centre.y - 0.32 * size, centre.z + 0.36 * size);
    this.camera.far = size * 20;
    this.camera.near = size / 2000;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    if (this.tiles.length) this.framed = true;
    if (this.marker) this.marker.scale.setScalar(Math.max(0.2, size / 300));
    this.requestRender();
  }

  // The other view follows this one's camera (and it this one's).
  linkCamera(other) {
    let syncing = false;
    const follow = (from, to) => from.controls.addEventListener('change', () => {
      if (syncing) return;
      syncing = true;
      to.camera.position.copy(from.camera.position);
      to.camera.quaternion.copy(from.camera.quaternion);
      to.controls.target.copy(from.controls.target);
      to.controls.update();
      to.requestRender();
      syncing = false;
    });
    follow(this, other);
    follow(other, this);
  }

  // Shares of the canvas: pixels that are not background, and of those the saturated ones
  // (the error and height colours; grey lines and shading are not).
  pixelStats() {
    this.render();
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    // The clear colour's sRGB bytes (THREE.Color would give linear values).
    const br = (BACKGROUND >> 16) & 255, bgG = (BACKGROUND >> 8) & 255, bb = BACKGROUND & 255;
    let drawn = 0, saturated = 0;
    for (let i = 0; i < px.length; i += 4) {
      const r = px[i], g = px[i + 1], b = px[i + 2];
      if (Math.abs(r - br) + Math.abs(g - bgG) + Math.abs(b - bb) <= 12) continue;
      ++drawn;
      if (Math.max(r, g, b) - Math.min(r, g, b) > 60) ++saturated;
    }
    return { width: w, height: h, drawn: drawn / (w * h), saturated: drawn ? saturated / drawn : 0 };
  }

  // Frames per second while the camera turns about its target: `frames` renders, each
  // followed by a 1-pixel readPixels so the time includes the GPU's (here SwiftShader's) work.
  measureFps(frames = 60, level = 'drawn') {
    if (level === 'coarse') this.forced = 'coarse';
    this.updateLevel();
    const gl = this.renderer.getContext();
    const px = new Uint8Array(4);
    const offset = this.camera.position.clone().sub(this.controls.target);
    const start = performance.now();
    for (let i = 0; i < frames; ++i) {
      offset.applyAxisAngle(new THREE.Vector3(0, 0, 1), (2 * Math.PI) / frames);
      this.camera.position.copy(this.controls.target).add(offset);
      this.camera.lookAt(this.controls.target);
      this.renderer.render(this.scene, this.camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    }
    const seconds = (performance.now() - start) / 1000;
    this.forced = null;
    this.updateLevel();
    this.controls.update();
    return frames / seconds;
  }

  // Triangles of a level ('coarse', 'fine'; the one on screen by default).
  triangleCount(level = this.drawnLevel) {
    return this.levels[level].reduce((n, t) => n + t.geometry.index.count / 3, 0);
  }
}
