// The viewer's controls (play, speed, scrubber, episode and method selectors) and its HUD.
const CSS = `
html, body { margin: 0; height: 100%; overflow: hidden; font: 13px/1.35 system-ui, sans-serif; color: #1d2430; }
#uavnav-canvas { position: fixed; inset: 0; }
.uavnav-panel { position: fixed; background: rgba(255,255,255,0.88); border: 1px solid #ccd3dc;
  border-radius: 6px; padding: 8px 10px; box-shadow: 0 1px 4px rgba(0,0,0,0.08); }
#uavnav-hud { top: 10px; left: 10px; min-width: 230px; font-variant-numeric: tabular-nums; }
#uavnav-hud b { display: inline-block; min-width: 78px; font-weight: 600; }
#uavnav-methods { top: 10px; right: 10px; max-height: 60vh; overflow-y: auto; }
#uavnav-methods label { display: block; white-space: nowrap; }
.swatch { display: inline-block; width: 10px; height: 10px; border-radius: 5px; margin: 0 5px 0 2px; }
#uavnav-controls { left: 10px; right: 10px; bottom: 10px; display: flex; gap: 10px; align-items: center; flex-wrap: wrap; }
#uavnav-scrub { flex: 1; min-width: 160px; }
#uavnav-legend { bottom: 62px; left: 10px; }
.outcome-success { color: #1b7f73; } .outcome-collision { color: #c1121f; } .outcome-timeout { color: #6c757d; }
.supervised { color: #d10087; font-weight: 600; }
#uavnav-error { position: fixed; top: 40%; left: 10%; right: 10%; color: #c1121f; font-size: 16px; }
`;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k.startsWith('on')) e.addEventListener(k.slice(2), v); else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function esc(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}

function fmt(x, digits = 2) {
  return Number.isFinite(x) ? x.toFixed(digits) : '–';
}

export function buildUi(rec, methodColor, handlers) {
  document.head.append(el('style', {}, CSS));
  const hud = el('div', { id: 'uavnav-hud', class: 'uavnav-panel' });
  const playButton = el('button', { id: 'uavnav-play', onclick: () => handlers.onPlay() }, 'play');
  const speed = el('select', { id: 'uavnav-speed', title: 'playback speed', onchange: () => handlers.onSpeed(Number(speed.value)) });
  for (const v of [0.25, 0.5, 1, 2, 4, 8, 16]) {
    const o = el('option', { value: String(v) }, `${v}×`);
    if (v === 1) o.selected = true;
    speed.append(o);
  }
  const scrub = el('input', { id: 'uavnav-scrub', type: 'range', min: '0', max: '1', step: '0.01', value: '0' });
  scrub.addEventListener('input', () => handlers.onScrub(Number(scrub.value)));
  const seedSelect = el('select', { id: 'uavnav-episode', title: 'episode (seed)', onchange: () => handlers.onSeed(Number(seedSelect.value)) });
  rec.seeds.forEach((seed, i) => seedSelect.append(el('option', { value: String(seed) }, `episode ${i} (seed ${seed})`)));
  const methodSelect = el('select', { id: 'uavnav-method', title: 'method shown in the HUD', onchange: () => handlers.onPrimary(methodSelect.value) });
  rec.methods.forEach((m) => methodSelect.append(el('option', { value: m }, m)));
  const controls = el('div', { id: 'uavnav-controls', class: 'uavnav-panel' },
    playButton, el('label', {}, 'speed ', speed), scrub, seedSelect, methodSelect);

  const boxes = new Map();
  const methods = el('div', { id: 'uavnav-methods', class: 'uavnav-panel' }, el('div', {}, el('b', {}, 'methods (overlay)')));
  for (const m of rec.methods) {
    const box = el('input', { type: 'checkbox', 'data-method': m });
    box.checked = true;
    box.addEventListener('change', () => handlers.onOverlay(m, box.checked));
    boxes.set(m, box);
    const swatch = el('span', { class: 'swatch' });
    swatch.style.background = methodColor.get(m);
    methods.append(el('label', {}, box, swatch, m));
  }
  const legend = el('div', { id: 'uavnav-legend', class: 'uavnav-panel' },
    'trail: clearance ', legendBar(rec.scenario.safetyDistance), ' · ',
    el('span', { class: 'supervised' }, 'supervisor'), ' · dashed blue: reference path');
  document.body.append(hud, methods, legend, controls);

  let current = null;
  return {
    setEpisode(episode, duration) {
      current = episode;
      seedSelect.value = String(episode.seed);
      methodSelect.value = episode.method;
      for (const [m, box] of boxes) box.disabled = m === episode.method;
      scrub.max = String(duration);
    },
    setOverlay(method, on) {
      boxes.get(method).checked = on;
    },
    setTime(t, duration, k, episode, playing) {
      const e = episode || current;
      playButton.textContent = playing ? 'pause' : 'play';
      scrub.value = String(t);
      const trigger = e.trigger[k];
      const sup = trigger === 0
        ? 'controller'
        : `<span class="supervised">${esc(rec.maneuvers[e.maneuver[k]])} (${esc(rec.triggers[trigger])})</span>`;
      const speedNow = Math.hypot(e.v[3 * k], e.v[3 * k + 1], e.v[3 * k + 2]);
      hud.innerHTML = [
        `<b>method</b>${esc(e.method)}`,
        `<b>seed</b>${e.seed}`,
        `<b>scene</b>${esc(e.scene.name)}`,
        `<b>outcome</b><span class="outcome-${esc(e.outcome)}">${esc(e.outcome)}</span> after ${e.steps} steps`,
        `<b>time</b>${fmt(t, 1)} / ${fmt(duration, 1)} s`,
        `<b>step</b>${k} / ${e.steps}`,
        `<b>clearance</b>${fmt(e.c[k])} m`,
        `<b>speed</b>${fmt(speedNow)} m/s`,
        `<b>position</b>${fmt(e.p[3 * k], 1)}, ${fmt(e.p[3 * k + 1], 1)}, ${fmt(e.p[3 * k + 2], 1)} m`,
        `<b>flying</b>${sup}`,
      ].join('<br>');
    },
  };
}

function legendBar(safetyDistance) {
  const bar = el('span', {});
  const d = safetyDistance;
  for (const [label, color] of [[`≤ 0`, '#d62828'], [`${d} m`, '#f78000'], [`${1.75 * d} m`, '#fcc733'], [`≥ ${3 * d} m`, '#299e8f']]) {
    const sw = el('span', { class: 'swatch' });
    sw.style.background = color;
    bar.append(sw, label, ' ');
  }
  return bar;
}
