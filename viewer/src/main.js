// uavnav replay viewer: draws a recording (uavnav eval --record / bench --record-episodes) with
// three.js. The data comes from window.UAVNAV_RECORDING (inlined by `uavnav view --out`) or
// from recording.json beside the page (`uavnav view --serve`). Test hook: window.uavnav.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { decodeRecording, stepAt, clearanceColor } from './recording.js';
import { buildUi } from './ui.js';

const METHOD_COLORS = ['#1d3557', '#e76f51', '#2a9d8f', '#9b5de5', '#f4a261', '#457b9d',
  '#e63946', '#6a994e', '#ff006e', '#8d99ae', '#bc6c25', '#00b4d8'];
const SUPERVISED_COLOR = '#ff00aa';

const hook = {
  ready: false,
  error: null,
};
window.uavnav = hook;

function textSprite(text, color) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const font = 'bold 44px sans-serif';
  ctx.font = font;
  const width = Math.ceil(ctx.measureText(text).width) + 24;
  canvas.width = width;
  canvas.height = 64;
  ctx.font = font;
  ctx.fillStyle = 'rgba(255,255,255,0.85)';
  ctx.fillRect(0, 0, width, 64);
  ctx.fillStyle = color;
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 12, 34);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
  const h = 0.9;
  sprite.scale.set(h * width / 64, h, 1);
  sprite.renderOrder = 10;
  return sprite;
}

function shapeGeometry(o) {
  if (o.shape === 'sphere') return new THREE.SphereGeometry(o.size[0], 32, 16);
  if (o.shape === 'voxels') {
    // Every box's 12 triangles in one geometry (not indexed: flat normals per face).
    const corners = [[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
      [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]];
    const b = o.boxes;
    const positions = new Float32Array((b.length / 6) * 108);
    let at = 0;
    for (let k = 0; k < b.length; k += 6) {
      for (const face of corners) {
        for (const c of face) {
          positions[at++] = b[k] + (c & 1 ? 0.5 : -0.5) * b[k + 3];
          positions[at++] = b[k + 1] + (c & 2 ? 0.5 : -0.5) * b[k + 4];
          positions[at++] = b[k + 2] + (c & 4 ? 0.5 : -0.5) * b[k + 5];
        }
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.computeVertexNormals();
    return g;
  }
  if (o.shape === 'mesh') {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(Array.from(o.vertices), 3));
    g.setIndex(o.triangles);
    g.computeVertexNormals();
    return g;
  }
  if (o.shape === 'box') return new THREE.BoxGeometry(o.size[0], o.size[1], o.size[2]);
  // three.js cylinders run along local y; ours along local z.
  const g = new THREE.CylinderGeometry(o.size[0], o.size[0], o.size[1], 40);
  g.rotateX(Math.PI / 2);
  return g;
}

function lineFrom(points, material) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  return new THREE.Line(g, material);
}

// The static part of one scene (the recording's scenario, or an episode's own): bounds, floor
// grid, obstacles, start and goal. All in one group, so that switching to an episode of another
// scene swaps it whole.
function buildWorld(rec, sc, scene) {
  const group = new THREE.Group();
  const [x0, y0, z0] = sc.boundsMin;
  const [x1, y1, z1] = sc.boundsMax;
  const grid = [];
  const spacing = Math.max(x1 - x0, y1 - y0) > 200 ? 10 : 5;
  for (let x = Math.ceil(x0 / spacing) * spacing; x <= x1 + 1e-9; x += spacing) grid.push(x, y0, z0, x, y1, z0);
  for (let y = Math.ceil(y0 / spacing) * spacing; y <= y1 + 1e-9; y += spacing) grid.push(x0, y, z0, x1, y, z0);
  const gridGeometry = new THREE.BufferGeometry();
  gridGeometry.setAttribute('position', new THREE.Float32BufferAttribute(grid, 3));
  group.add(new THREE.LineSegments(gridGeometry, new THREE.LineBasicMaterial({ color: 0xb8c0cc })));
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(x1 - x0, y1 - y0),
    new THREE.MeshBasicMaterial({ color: 0xf1f3f6, side: THREE.DoubleSide }));
  floor.position.set((x0 + x1) / 2, (y0 + y1) / 2, z0 - 0.01);
  group.add(floor);
  const box = new THREE.Box3(new THREE.Vector3(x0, y0, z0), new THREE.Vector3(x1, y1, z1));
  group.add(new THREE.Box3Helper(box, 0x6c757d));

  // Static obstacles share one material; a map file's voxel boxes (thousands) are drawn as one
  // instanced mesh, each obstacle keeping an invisible stand-in for its pose.
  const staticMaterial = new THREE.MeshStandardMaterial({ color: 0x8a9bb0, roughness: 0.8, transparent: true, opacity: 0.9, side: THREE.DoubleSide });
  const staticBoxes = sc.obstacles.filter((o) => !o.dynamic && o.shape === 'box').length;
  const instanced = staticBoxes > 200
    ? new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), staticMaterial, staticBoxes) : null;
  let instance = 0;
  const obstacles = sc.obstacles.map((o) => {
    if (instanced && !o.dynamic && o.shape === 'box') {
      const mesh = new THREE.Object3D();
      mesh.quaternion.set(o.rotation[1], o.rotation[2], o.rotation[3], o.rotation[0]);
      mesh.position.set(...o.position);
      mesh.scale.set(o.size[0], o.size[1], o.size[2]);
      mesh.updateMatrix();
      instanced.setMatrixAt(instance++, mesh.matrix);
      return { mesh, path: null };
    }
    const material = o.dynamic
      ? new THREE.MeshStandardMaterial({ color: 0xf4a261, roughness: 0.6, transparent: true, opacity: 0.85 })
      : staticMaterial;
    const mesh = new THREE.Mesh(shapeGeometry(o), material);
    mesh.quaternion.set(o.rotation[1], o.rotation[2], o.rotation[3], o.rotation[0]);
    mesh.position.set(...o.position);
    mesh.visible = !o.dynamic;
    group.add(mesh);
    let path = null;
    if (o.dynamic && o.path.length >= 6) {
      const loop = Array.from(o.path).concat([o.path[0], o.path[1], o.path[2]]);
      path = lineFrom(loop, new THREE.LineDashedMaterial({ color: 0xe09f5a, dashSize: 0.6, gapSize: 0.4 }));
      path.computeLineDistances();
      path.visible = false;
      group.add(path);
    }
    return { mesh, path };
  });
  if (instanced) {
    instanced.instanceMatrix.needsUpdate = true;
    group.add(instanced);
  }

  const start = new THREE.Mesh(new THREE.SphereGeometry(0.5, 24, 12),
    new THREE.MeshStandardMaterial({ color: 0x2a9d8f }));
  start.position.set(...sc.start);
  group.add(start);
  const goal = new THREE.Mesh(new THREE.SphereGeometry(Math.max(rec.scenario.successRadius, 0.3), 32, 16),
    new THREE.MeshStandardMaterial({ color: 0xe63946, transparent: true, opacity: 0.45 }));
  goal.position.set(...sc.goal);
  group.add(goal);
  for (const [p, label, color] of [[sc.start, 'start', '#2a9d8f'], [sc.goal, 'goal', '#e63946']]) {
    const sprite = textSprite(label, color);
    sprite.position.set(p[0], p[1], p[2] + 1.8);
    group.add(sprite);
  }
  scene.add(group);
  return { scene: sc, group, obstacles, start, goal };
}

function disposeGroup(group) {
  group.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) {
      if (o.material.map) o.material.map.dispose();
      o.material.dispose();
    }
  });
}

// The objects of one shown episode: the UAV sphere, its trail, supervised segments, labels.
function buildFlight(rec, episode, color, primary, scene) {
  const group = new THREE.Group();
  const n = episode.t.length;
  const uavColor = new THREE.Color(color);
  const uav = new THREE.Mesh(new THREE.SphereGeometry(rec.scenario.uavRadius, 24, 12),
    new THREE.MeshStandardMaterial({ color: uavColor, emissive: uavColor, emissiveIntensity: 0.3 }));
  group.add(uav);
  // A drop line to the floor: depth cue for a 0.3 m sphere in a 60 m world.
  const drop = lineFrom([0, 0, 0, 0, 0, -1], new THREE.LineBasicMaterial({ color: uavColor, transparent: true, opacity: 0.5 }));
  group.add(drop);

  const trailGeometry = new THREE.BufferGeometry();
  trailGeometry.setAttribute('position', new THREE.Float32BufferAttribute(episode.p, 3));
  const colors = new Float32Array(3 * n);
  const c = new THREE.Color();
  for (let k = 0; k < n; ++k) {
    if (primary) clearanceColor(episode.c[k], rec.scenario.safetyDistance, c);
    else c.copy(uavColor);
    colors.set([c.r, c.g, c.b], 3 * k);
  }
  trailGeometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  // The primary episode's reference path (its layout's own, or the recording's).
  let ref = null;
  if (primary && episode.reference.length >= 6) {
    ref = lineFrom(episode.reference,
      new THREE.LineDashedMaterial({ color: 0x3a86ff, dashSize: 1.0, gapSize: 0.5 }));
    ref.computeLineDistances();
    group.add(ref);
  }
  const trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({
    vertexColors: true, transparent: !primary, opacity: primary ? 1 : 0.7 }));
  group.add(trail);

  // Supervised steps: segment k-1 → k when the supervisor flew step k.
  const segments = [];
  const segmentEnds = [];
  const takeovers = [];
  for (let k = 1; k < n; ++k) {
    if (episode.trigger[k] === 0) continue;
    segments.push(...episode.p.slice(3 * (k - 1), 3 * k + 3));
    segmentEnds.push(k);
    if (episode.trigger[k - 1] === 0) takeovers.push(k);
  }
  let supervised = null;
  if (segments.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
    supervised = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: SUPERVISED_COLOR }));
    group.add(supervised);
  }
  const labels = takeovers.map((k) => {
    const name = rec.maneuvers[episode.maneuver[k]] || 'maneuver';
    const sprite = textSprite(name.replace('_', ' '), SUPERVISED_COLOR);
    sprite.position.set(episode.p[3 * k], episode.p[3 * k + 1], episode.p[3 * k + 2] + 1.2);
    const marker = new THREE.Mesh(new THREE.OctahedronGeometry(0.35),
      new THREE.MeshBasicMaterial({ color: SUPERVISED_COLOR }));
    marker.position.set(episode.p[3 * k], episode.p[3 * k + 1], episode.p[3 * k + 2]);
    group.add(sprite, marker);
    return { k, sprite, marker };
  });
  scene.add(group);
  return { episode, group, uav, drop, trail, supervised, segmentEnds, labels, uavColor, ref, step: 0 };
}

function start(raw) {
  const rec = decodeRecording(raw);
  const container = document.createElement('div');
  container.id = 'uavnav-canvas';
  document.body.appendChild(container);
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-30, -50, 80);
  scene.add(sun);

  const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 1000);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  // The view of a scene's bounds, from the south-west, above.
  function frameBounds(sc) {
    const center = new THREE.Vector3().fromArray(sc.boundsMin).add(new THREE.Vector3().fromArray(sc.boundsMax)).multiplyScalar(0.5);
    const extent = Math.max(sc.boundsMax[0] - sc.boundsMin[0], sc.boundsMax[1] - sc.boundsMin[1]);
    camera.far = 20 * extent;
    camera.updateProjectionMatrix();
    camera.position.set(center.x - 0.55 * extent, center.y - 1.05 * extent, center.z + 0.75 * extent);
    controls.target.copy(center).setZ(sc.boundsMin[2] + 5);
    controls.update();
  }
  const sameBounds = (a, b) => a.boundsMin.every((x, k) => x === b.boundsMin[k]) && a.boundsMax.every((x, k) => x === b.boundsMax[k]);

  // The scene drawn: the primary episode's (rebuilt when an episode of another scene is selected).
  let world = null;
  function showScene(sc) {
    if (world && world.scene === sc) return;
    const reframe = !world || !sameBounds(world.scene, sc);
    if (world) {
      scene.remove(world.group);
      disposeGroup(world.group);
    }
    world = buildWorld(rec, sc, scene);
    if (reframe) frameBounds(sc);
  }
  const methodColor = new Map(rec.methods.map((m, i) => [m, METHOD_COLORS[i % METHOD_COLORS.length]]));

  const state = {
    primary: 0, overlays: new Set(rec.methods), time: 0, playing: false, speed: 1,
    flights: [], duration: 0, obstacleSource: null, lastFrame: null,
  };

  const ui = buildUi(rec, methodColor, {
    onPlay: () => (state.playing ? hook.pause() : hook.play()),
    onSpeed: (v) => { state.speed = v; },
    onScrub: (t) => hook.seek(t),
    onSeed: (seed) => {
      const same = rec.bySeedMethod.get(seed);
      const method = rec.episodes[state.primary].method;
      hook.select(same.has(method) ? same.get(method) : same.values().next().value);
    },
    onPrimary: (method) => {
      const idx = rec.bySeedMethod.get(rec.episodes[state.primary].seed).get(method);
      if (idx !== undefined) hook.select(idx);
    },
    onOverlay: (method, on) => {
      if (on) state.overlays.add(method); else state.overlays.delete(method);
      rebuild();
    },
  });

  function rebuild() {
    for (const f of state.flights) {
      scene.remove(f.group);
      f.group.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
    }
    const main = rec.episodes[state.primary];
    showScene(main.scene);
    // Overlaid: the other methods on the same seed in the same scene (a method with a mission
    // of its own flew another scene).
    const shown = [state.primary];
    for (const [method, idx] of rec.bySeedMethod.get(main.seed)) {
      if (idx !== state.primary && state.overlays.has(method) && rec.episodes[idx].scene === main.scene) shown.push(idx);
    }
    // Overlays first, the primary drawn last (on top).
    state.flights = shown.slice(1).map((i) => buildFlight(rec, rec.episodes[i], methodColor.get(rec.episodes[i].method), false, scene));
    state.flights.push(buildFlight(rec, main, methodColor.get(main.method), true, scene));
    state.duration = Math.max(...shown.map((i) => rec.episodes[i].t[rec.episodes[i].t.length - 1]));
    // Every shown episode has the same seed and scene, hence the same obstacle motion: take the
    // longest.
    state.obstacleSource = shown.map((i) => rec.episodes[i]).reduce((a, b) => (b.t.length > a.t.length ? b : a));
    world.obstacles.forEach((o, i) => {
      if (!main.scene.obstacles[i].dynamic) return;
      const active = main.moving.includes(i);
      o.mesh.visible = active;
      if (o.path) o.path.visible = active;
    });
    state.time = Math.min(state.time, state.duration);
    ui.setEpisode(main, state.duration);
    update();
  }

  const tmp = new THREE.Vector3();
  function positionAt(episode, array, stride, offset, t, out) {
    const { k, alpha } = stepAt(episode.t, t);
    const a = stride * k + offset;
    out.set(array[a], array[a + 1], array[a + 2]);
    if (alpha > 0) {
      const b = a + stride;
      out.lerp(tmp.set(array[b], array[b + 1], array[b + 2]), alpha);
    }
    return k;
  }

  function update() {
    const t = state.time;
    for (const f of state.flights) {
      const e = f.episode;
      f.step = positionAt(e, e.p, 3, 0, t, f.uav.position);
      f.drop.position.copy(f.uav.position);
      f.drop.scale.set(1, 1, f.uav.position.z - world.scene.boundsMin[2]);
      f.trail.geometry.setDrawRange(0, f.step + 1);
      if (f.supervised) {
        let count = 0;
        while (count < f.segmentEnds.length && f.segmentEnds[count] <= f.step) ++count;
        f.supervised.geometry.setDrawRange(0, 2 * count);
      }
      for (const l of f.labels) l.sprite.visible = l.marker.visible = l.k <= f.step;
      const flying = e.trigger[f.step] !== 0;
      f.uav.material.color.set(flying ? SUPERVISED_COLOR : f.uavColor);
    }
    const src = state.obstacleSource;
    if (src) {
      const m = src.moving.length;
      src.moving.forEach((i, j) => positionAt(src, src.obstacles, 3 * m, 3 * j, t, world.obstacles[i].mesh.position));
    }
    const main = state.flights[state.flights.length - 1];
    ui.setTime(t, state.duration, main.step, main.episode, state.playing);
  }

  function resize() {
    const w = window.innerWidth;
    const h = window.innerHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();

  function frame(now) {
    if (state.playing && state.lastFrame !== null) {
      state.time = Math.min(state.duration, state.time + state.speed * (now - state.lastFrame) / 1000);
      if (state.time >= state.duration) state.playing = false;
      update();
    }
    state.lastFrame = now;
    controls.update();
    renderer.render(scene, camera);
    if (!hook.ready) hook.ready = true;
    requestAnimationFrame(frame);
  }

  Object.assign(hook, {
    episodeCount: () => rec.episodes.length,
    select: (i) => {
      if (!(i >= 0 && i < rec.episodes.length)) throw new RangeError(`episode ${i} of ${rec.episodes.length}`);
      state.primary = i;
      state.time = 0;
      state.overlays.add(rec.episodes[i].method);
      ui.setOverlay(rec.episodes[i].method, true);
      rebuild();
    },
    play: () => {
      if (state.time >= state.duration) state.time = 0;
      state.playing = true;
      state.lastFrame = null;
      update();
    },
    pause: () => { state.playing = false; update(); },
    seek: (t) => { state.time = Math.max(0, Math.min(state.duration, Number(t))); update(); },
    time: () => state.time,
    stepIndex: () => state.flights[state.flights.length - 1].step,
    selected: () => state.primary,
    uavPosition: () => state.flights[state.flights.length - 1].uav.position.toArray(),
    trail: () => {
      const f = state.flights[state.flights.length - 1];
      return Array.from(f.trail.geometry.getAttribute('position').array.slice(0, 3 * (f.step + 1)));
    },
    shownMethods: () => state.flights.map((f) => f.episode.method),
    // Episode i's scene as decoded from the recording (-1: the recording's scenario).
    episodeScene: (i) => {
      const sc = rec.episodes[i].scene;
      return {
        id: sc.id, name: sc.name, boundsMin: sc.boundsMin, boundsMax: sc.boundsMax,
        start: sc.start, goal: sc.goal, obstacles: sc.obstacles.length,
      };
    },
    // What is drawn now: the scene's bounds, start and goal meshes, every obstacle mesh.
    drawnScene: () => ({
      id: world.scene.id,
      name: world.scene.name,
      boundsMin: world.scene.boundsMin,
      boundsMax: world.scene.boundsMax,
      start: world.start.position.toArray(),
      goal: world.goal.position.toArray(),
      reference: (() => {
        const ref = state.flights[state.flights.length - 1].ref;
        return ref ? Array.from(ref.geometry.getAttribute('position').array) : [];
      })(),
      obstacles: world.obstacles.map((o, i) => ({
        name: world.scene.obstacles[i].name,
        dynamic: world.scene.obstacles[i].dynamic,
        visible: o.mesh.visible,
        position: o.mesh.position.toArray(),
        // Triangles drawn for it (a map's voxel or mesh chunk: all of its boxes' or triangles).
        triangles: o.mesh.geometry ? (o.mesh.geometry.index ? o.mesh.geometry.index.count
          : o.mesh.geometry.getAttribute('position').count) / 3 : 0,
      })),
    }),
  });
  rebuild();
  requestAnimationFrame(frame);
}

function fail(message) {
  hook.error = message;
  const div = document.createElement('pre');
  div.id = 'uavnav-error';
  div.textContent = `uavnav viewer: ${message}`;
  document.body.appendChild(div);
  console.error(`uavnav viewer: ${message}`);
}

function main() {
  const run = (raw) => {
    try {
      start(raw);
    } catch (e) {
      fail(e.message);
    }
  };
  if (window.UAVNAV_RECORDING) {
    run(window.UAVNAV_RECORDING);
  } else {
    fetch('recording.json')
      .then((r) => (r.ok ? r.json() : Promise.reject(new Error(`recording.json: HTTP ${r.status}`))))
      .then(run, (e) => fail(e.message));
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
