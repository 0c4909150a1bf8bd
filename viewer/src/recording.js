// Decodes a uavnav recording (docs/viewer.md: versions 1 and 2, millimetres and milliseconds)
// into metres and seconds, and answers "which step is at time t". Version 2 adds the episodes'
// own scenes (a generator's layouts, a bench method's own mission): `scenes`, each episode's
// `scene` index (-1: the recording's scenario) and its own `reference_path`.
export const FORMAT = 'uavnav-recording';
export const VERSIONS = [1, 2];

function metres(array, key) {
  if (!Array.isArray(array)) throw new Error(`${key}: expected an array`);
  const out = new Float64Array(array.length);
  for (let i = 0; i < array.length; ++i) out[i] = array[i] === null ? Infinity : array[i] / 1000;
  return out;
}

// A scene's geometry (the keys every scene has), `key` naming it in errors.
function decodeScene(s, key, id) {
  if (!s || !Array.isArray(s.obstacles)) throw new Error(`${key}.obstacles: expected an array`);
  return {
    id,
    name: s.name,
    boundsMin: Array.from(metres(s.bounds_min, `${key}.bounds_min`)),
    boundsMax: Array.from(metres(s.bounds_max, `${key}.bounds_max`)),
    minAltitude: s.min_altitude / 1000,
    start: Array.from(metres(s.start, `${key}.start`)),
    goal: Array.from(metres(s.goal, `${key}.goal`)),
    obstacles: s.obstacles.map((o, i) => ({
      name: o.name,
      shape: o.shape,
      size: Array.from(metres(o.size, `${key}.obstacles[${i}].size`)),
      rotation: o.rotation,
      dynamic: o.dynamic,
      trajectory: o.trajectory,
      position: Array.from(metres(o.position, `${key}.obstacles[${i}].position`)),
      path: metres(o.path, `${key}.obstacles[${i}].path`),
      // A map file's mesh chunk: local vertices (metres, flat) and triangle indices.
      ...(o.shape === 'mesh' ? {
        vertices: metres(o.vertices, `${key}.obstacles[${i}].vertices`),
        triangles: Array.from(o.triangles || []),
      } : {}),
      // An OctoMap's chunk: per box its local centre and full edges (metres, flat).
      ...(o.shape === 'voxels' ? { boxes: metres(o.boxes, `${key}.obstacles[${i}].boxes`) } : {}),
    })),
  };
}

export function decodeRecording(raw) {
  if (!raw || raw.format !== FORMAT) throw new Error(`not a uavnav recording (format ${JSON.stringify(raw && raw.format)})`);
  if (!VERSIONS.includes(raw.version)) throw new Error(`recording version ${raw.version}, this viewer reads ${VERSIONS.join(' and ')}`);
  const s = raw.scenario;
  // Scene id -1 is the recording's scenario, 0.. its entries of `scenes`.
  const scenario = decodeScene(s, 'scenario', -1);
  Object.assign(scenario, {
    uavRadius: s.uav_radius / 1000,
    safetyDistance: s.safety_distance / 1000,
    successRadius: s.success_radius / 1000,
  });
  const scenes = raw.version >= 2
    ? (Array.isArray(raw.scenes) ? raw.scenes : []).map((x, k) => decodeScene(x, `scenes[${k}]`, k))
    : [];
  const episodes = raw.episodes.map((e, i) => {
    const n = e.steps + 1;
    const key = `episodes[${i}]`;
    if (e.t.length !== n || e.p.length !== 3 * n) throw new Error(`${key}: arrays do not match steps = ${e.steps}`);
    const sceneId = raw.version >= 2 ? e.scene : -1;
    if (!(Number.isInteger(sceneId) && sceneId >= -1 && sceneId < scenes.length)) {
      throw new Error(`${key}.scene: expected an integer in [-1, ${scenes.length - 1}], got ${sceneId}`);
    }
    return {
      index: i,
      method: e.method,
      seed: e.seed,
      scene: sceneId < 0 ? scenario : scenes[sceneId],
      // The episode's own reference (version 2: planned for its layout), or the recording's
      // when it flew the recording's scenario.
      reference: raw.version >= 2 && Array.isArray(e.reference_path) && e.reference_path.length
        ? metres(e.reference_path, `${key}.reference_path`)
        : (sceneId < 0 ? metres(raw.reference_path, 'reference_path') : new Float64Array(0)),
      outcome: e.outcome,
      ret: e.return,
      steps: e.steps,
      moving: e.moving_obstacles,
      t: metres(e.t, `${key}.t`),
      p: metres(e.p, `${key}.p`),
      v: metres(e.v, `${key}.v`),
      c: metres(e.c, `${key}.c`),
      trigger: Int8Array.from(e.trigger),
      maneuver: Int8Array.from(e.maneuver),
      obstacles: metres(e.obstacles, `${key}.obstacles`),
    };
  });
  if (episodes.length === 0) throw new Error('the recording has no episodes');
  const methods = [];
  const seeds = [];
  const bySeedMethod = new Map();
  for (const e of episodes) {
    if (!methods.includes(e.method)) methods.push(e.method);
    if (!bySeedMethod.has(e.seed)) {
      seeds.push(e.seed);
      bySeedMethod.set(e.seed, new Map());
    }
    if (!bySeedMethod.get(e.seed).has(e.method)) bySeedMethod.get(e.seed).set(e.method, e.index);
  }
  return {
    scenario, scenes, episodes, methods, seeds, bySeedMethod,
    referencePath: metres(raw.reference_path, 'reference_path'),
    maneuvers: raw.maneuvers,
    triggers: raw.triggers,
  };
}

// The last step k with times[k] <= t (0 before the start), and how far t is toward step k + 1.
export function stepAt(times, t) {
  const n = times.length;
  if (!(t > times[0])) return { k: 0, alpha: 0 };
  if (t >= times[n - 1]) return { k: n - 1, alpha: 0 };
  let lo = 0;
  let hi = n - 1;  // times[lo] <= t < times[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return { k: lo, alpha: (t - times[lo]) / (times[hi] - times[lo]) };
}

// Trail colour for a clearance c (metres), in units of the safety distance d: red at contact,
// orange at d, yellow at 1.75 d (the 3.5 m caution distance for d = 2 m), green from 3 d.
// Writes into `out` (a THREE.Color).
const STOPS = [[0, [0.84, 0.16, 0.16]], [1, [0.97, 0.5, 0.0]], [1.75, [0.99, 0.78, 0.2]], [3, [0.16, 0.62, 0.56]]];
export function clearanceColor(c, safetyDistance, out) {
  const x = Number.isFinite(c) ? c / Math.max(safetyDistance, 1e-6) : Infinity;
  let rgb = STOPS[STOPS.length - 1][1];
  if (x <= STOPS[0][0]) rgb = STOPS[0][1];
  for (let i = 1; i < STOPS.length; ++i) {
    if (x < STOPS[i][0]) {
      const [x0, a] = STOPS[i - 1];
      const [x1, b] = STOPS[i];
      const f = Math.max(0, (x - x0) / (x1 - x0));
      rgb = a.map((v, j) => v + f * (b[j] - v));
      break;
    }
  }
  out.setRGB(rgb[0], rgb[1], rgb[2]);
  return out;
}
