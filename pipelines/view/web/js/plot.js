// Per-frame error (m, left axis) and time (ms, right axis) of a run, with the chosen frame
// marked. Plain 2-D canvas: a few hundred to a few thousand points need nothing more.

export function drawPlot(canvas, traj, frame) {
  const ratio = window.devicePixelRatio || 1;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  canvas.width = w * ratio;
  canvas.height = h * ratio;
  const g = canvas.getContext('2d');
  g.scale(ratio, ratio);
  g.clearRect(0, 0, w, h);
  g.font = '11px system-ui, sans-serif';
  const frames = traj ? traj.frames : 0;
  const left = 62, right = 56, top = 8, bottom = 18;
  const pw = w - left - right, ph = h - top - bottom;
  g.strokeStyle = '#2a3038';
  g.strokeRect(left, top, pw, ph);
  if (!frames) return;
  const x = (i) => left + (frames > 1 ? (i / (frames - 1)) * pw : 0);
  const series = (values, colour, unit, scale, side) => {
    if (!values || !values.length) return;
    const shown = values.map((v) => v * scale);
    const max = Math.max(...shown.filter(Number.isFinite), 1e-9);
    g.strokeStyle = colour;
    g.beginPath();
    shown.forEach((v, i) => {
      const y = top + ph - (v / max) * ph;
      if (i === 0) g.moveTo(x(i), y); else g.lineTo(x(i), y);
    });
    g.stroke();
    g.fillStyle = colour;
    g.textAlign = side === 'left' ? 'right' : 'left';
    const tx = side === 'left' ? left - 4 : left + pw + 4;
    g.fillText(`${max >= 100 ? Math.round(max) : max.toPrecision(3)} ${unit}`, tx, top + 10);
    g.fillText(`0 ${unit}`, tx, top + ph);
  };
  series(traj.error_m, '#ff8a4d', 'mm', 1000, 'left');
  series(traj.time_s, '#4dc3ff', 'ms', 1000, 'right');
  g.fillStyle = '#8b949e';
  g.textAlign = 'left';
  g.fillText(`${traj.error_m ? 'position error vs ground truth (orange), ' : ''}time per frame (blue); frame 0 … ${frames - 1}`, left, h - 4);
  g.strokeStyle = '#ff4d4d';
  g.beginPath();
  g.moveTo(x(frame), top);
  g.lineTo(x(frame), top + ph);
  g.stroke();
}
