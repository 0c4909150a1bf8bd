// Decodes a uavnav recording (README "Recordings": version 1, millimetres and milliseconds)
// into metres and seconds, and answers "which step is at time t".
export const FORMAT = 'uavnav-recording';
export const VERSION = 1;

function metres(array, key) {
  if (!Array.isArray(array)) throw new Error(`${key}: expected an array`);
  const out = new Float64Array(array.length);
  for (let i = 0; i < array.length; ++i) out[i] = array[i] === null ? Infinity : array[i] / 1000;
  return out;
}

export function decodeRecording(raw) {
  if (!raw || raw.format !== FORMAT) throw new Error(`not a uavnav recording (format ${JSON.stringify(raw && raw.format)})`);
  if (raw.version !== VERSION) throw new Error(`recording version ${raw.version}, this viewer reads ${VERSION}`);
  const s = raw.scenario;
  const scenario = {
    name: s.name,
    boundsMin: Array.from(metres(s.bounds_min, 'bounds_min')),
    boundsMax: Array.from(metres(s.bounds_max, 'bounds_max')),
    start: Array.from(metres(s.start, 'start')),
    goal: Array.from(metres(s.goal, 'goal')),
    uavRadius: s.uav_radius / 1000,
    safetyDistance: s.safety_distance / 1000,
    successRadius: s.success_radius / 1000,
    obstacles: s.obstacles.map((o, i) => ({
      name: o.name,
      shape: o.shape,
      size: Array.from(metres(o.size, `obstacles[${i}].size`)),
      rotation: o.rotation,
      dynamic: o.dynamic,
      trajectory: o.trajectory,
      position: Array.from(metres(o.position, `obstacles[${i}].position`)),
      path: metres(o.path, `obstacles[${i}].path`),
    })),
  };
  const episodes = raw.episodes.map((e, i) => {
    const n = e.steps + 1;
    const key = `episodes[${i}]`;
    if (e.t.length !== n || e.p.length !== 3 * n) throw new Error(`${key}: arrays do not match steps = ${e.steps}`);
    return {
      index: i,
      method: e.method,
      seed: e.seed,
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
    scenario, episodes, methods, seeds, bySeedMethod,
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
