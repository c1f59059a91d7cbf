// Colour scales and the legend. Turbo (Mikhailov 2019, polynomial fit) for error and height:
// perceptually ordered and readable on the dark background.

export function turbo(t) {
  const x = Math.min(1, Math.max(0, t));
  const r = 0.13572138 + x * (4.6153926 + x * (-42.66032258 + x * (132.13108234 + x * (-152.94239396 + x * 59.28637943))));
  const g = 0.09140261 + x * (2.19418839 + x * (4.84296658 + x * (-14.18503333 + x * (4.27729857 + x * 2.82956604))));
  const b = 0.1066733 + x * (12.64194608 + x * (-60.58204836 + x * (110.36276771 + x * (-89.90310912 + x * 27.34824973))));
  return [Math.min(1, Math.max(0, r)), Math.min(1, Math.max(0, g)), Math.min(1, Math.max(0, b))];
}

// Fills `legend` (a .legend div) for a mode: {title, min, max, unit} or a normal key.
export function drawLegend(legend, mode) {
  legend.innerHTML = '';
  const title = document.createElement('div');
  title.textContent = mode.title;
  legend.appendChild(title);
  const bar = document.createElement('canvas');
  bar.width = 180;
  bar.height = 12;
  const g = bar.getContext('2d');
  for (let x = 0; x < bar.width; ++x) {
    const c = mode.normal ? normalKey(x / (bar.width - 1)) : turbo(x / (bar.width - 1));
    g.fillStyle = `rgb(${c.map((v) => Math.round(v * 255)).join(',')})`;
    g.fillRect(x, 0, 1, bar.height);
  }
  legend.appendChild(bar);
  const ticks = document.createElement('div');
  ticks.className = 'ticks';
  const labels = mode.normal
    ? ['−x', 'x / y / z up', '+z']
    : [mode.min, (mode.min + mode.max) / 2, mode.max].map((v) => `${v.toFixed(mode.digits ?? 2)} ${mode.unit}`);
  if (mode.clipped) labels[2] = `≥ ${labels[2]}`;
  for (const text of labels) {
    const span = document.createElement('span');
    span.textContent = text;
    ticks.appendChild(span);
  }
  legend.appendChild(ticks);
}

// What a normal's colour looks like along the bar: from (-1,0,0) over (0,0,1) to (1,0,0)
// mapped as rgb = (n + 1) / 2.
function normalKey(t) {
  const a = Math.PI * t;
  const n = [-Math.cos(a), 0, Math.sin(a)];
  return n.map((v) => (v + 1) / 2);
}
