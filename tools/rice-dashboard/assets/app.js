// rice-dashboard's page: one card per production line, kept up to date from
// the server-sent events of /events. Every string that came from the broker
// (line names, status, warnings, health) goes into the page as text
// (textContent), never as markup; the charts are drawn on <canvas> here.
'use strict';

const TREND = { T: 0, BATCH: 1, COUNT: 2, COUNT_LOW: 3, COUNT_HIGH: 4, MASS: 5, MASS_LOW: 6, MASS_HIGH: 7 };
const COLOURS = { count: '#1f5fa8', mass: '#c0561b', grid: '#d9dde3', axis: '#59606b', bars: '#6b8f3a', tau: '#b3261e' };

const lines = new Map();  // name -> { data, trend, card: {...elements} }
let historyMs = 8 * 3600 * 1000;
let clockOffsetMs = 0;    // server clock - page clock

function el(tag, className, text) {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function isNumber(v) { return typeof v === 'number' && isFinite(v); }
function pct(v) { return isNumber(v) ? v.toFixed(1) : '–'; }

function statusClass(status) {
  return status === 'online' || status === 'offline' ? status : 'unknown';
}

function ago(ms) {
  if (!isNumber(ms) || ms <= 0) return 'never';
  const s = Math.max(0, Math.round((Date.now() + clockOffsetMs - ms) / 1000));
  if (s < 90) return s + ' s ago';
  if (s < 5400) return Math.round(s / 60) + ' min ago';
  return (s / 3600).toFixed(1) + ' h ago';
}

// ---- the card of one line -------------------------------------------------

function figure(title) {
  const box = el('div', 'figure');
  box.append(el('span', 'figure-title', title));
  const value = el('span', 'figure-value', '–');
  const unit = el('span', 'figure-unit', ' %');
  const interval = el('span', 'figure-interval', '');
  const line = el('div', 'figure-line');
  line.append(value, unit);
  box.append(line, interval);
  return { box, value, interval };
}

function makeCard(name) {
  const section = el('section', 'line');
  const head = el('div', 'line-head');
  const title = el('h2', 'line-name', name);
  const status = el('span', 'status unknown', 'unknown');
  head.append(title, status);

  const count = figure('by count');
  const mass = figure('by mass');
  const figures = el('div', 'figures');
  figures.append(count.box, mass.box);
  count.box.classList.add('count');
  mass.box.classList.add('mass');

  const facts = el('p', 'facts', '');
  const trendTitle = el('h3', '', 'Trend (95 % interval as a band)');
  const trendCanvas = el('canvas', 'trend');
  const legend = el('p', 'legend');
  const countKey = el('span', 'key count', 'by count');
  const massKey = el('span', 'key mass', 'by mass');
  legend.append(countKey, massKey);
  const histTitle = el('h3', '', 'Lengths of the last batch');
  const histCanvas = el('canvas', 'histogram');
  const histNote = el('p', 'note', '');

  const warnTitle = el('h3', '', 'Warnings');
  const warnings = el('ul', 'warnings');
  const healthTitle = el('h3', '', 'Health');
  const health = el('dl', 'health');
  const rejected = el('p', 'rejected', '');
  const snapTitle = el('h3', '', 'Snapshot');
  const snapshot = el('img', 'snapshot');
  snapshot.alt = 'last snapshot of this line';
  const noSnapshot = el('p', 'note', 'no snapshot yet');

  const left = el('div', 'col');
  left.append(figures, facts, trendTitle, trendCanvas, legend, histTitle, histCanvas, histNote);
  const right = el('div', 'col');
  right.append(warnTitle, warnings, healthTitle, health, snapTitle, snapshot, noSnapshot, rejected);
  const body = el('div', 'line-body');
  body.append(left, right);
  section.append(head, body);
  return { section, title, status, count, mass, facts, trendCanvas, histCanvas, histNote, warnings, health,
           rejected, snapshot, noSnapshot };
}

function setInterval95(target, value, low, high) {
  target.value.textContent = pct(value);
  target.interval.textContent = isNumber(low) && isNumber(high)
    ? '95 %: ' + pct(low) + ' – ' + pct(high) : '95 %: –';
}

function renderWarnings(list, batch) {
  list.replaceChildren();
  const items = batch && Array.isArray(batch.warnings) ? batch.warnings : [];
  if (items.length === 0) {
    list.append(el('li', 'none', batch ? 'none' : 'no batch yet'));
    return;
  }
  for (const w of items) {
    const item = el('li', 'warning');
    item.append(el('span', 'code', String(w && w.code !== undefined ? w.code : '?')));
    item.append(document.createTextNode(' ' + String(w && w.message !== undefined ? w.message : '')));
    list.append(item);
  }
}

// Health: every key and value shown as text; nested objects as a.b.
function flatten(value, prefix, out) {
  if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
    for (const key of Object.keys(value)) flatten(value[key], prefix ? prefix + '.' + key : key, out);
  } else {
    out.push([prefix, typeof value === 'string' ? value : JSON.stringify(value)]);
  }
  return out;
}

function renderHealth(dl, health) {
  dl.replaceChildren();
  if (!health) {
    dl.append(el('dd', 'none', 'no health message yet'));
    return;
  }
  // ricepublish puts stream_id and line first: the card already says which line.
  for (const [key, value] of flatten(health, '', []))
    if (key !== 'stream_id' && key !== 'line') dl.append(el('dt', '', key), el('dd', '', value));
}

function render(line) {
  const c = line.card, d = line.data, b = d.latest_batch;
  c.title.textContent = d.name;
  c.status.textContent = d.status;
  c.status.className = 'status ' + statusClass(d.status);
  c.section.classList.toggle('is-offline', statusClass(d.status) === 'offline');
  if (b) {
    const countLow = isNumber(b.broken_pct_count_wilson_low) ? b.broken_pct_count_wilson_low : null;
    const countHigh = isNumber(b.broken_pct_count_wilson_high) ? b.broken_pct_count_wilson_high : null;
    setInterval95(c.count, b.broken_pct_count, countLow, countHigh);
    setInterval95(c.mass, b.broken_pct_mass, b.broken_pct_mass_ci95_low, b.broken_pct_mass_ci95_high);
    const parts = ['batch ' + b.batch + (b.partial === true ? ' (cut short by end of stream)' : '')];
    if (isNumber(b.singles)) parts.push(b.singles + ' kernels');
    if (isNumber(b.head_length_mm)) parts.push('head length ' + b.head_length_mm.toFixed(2) + ' mm');
    if (isNumber(b.threshold_mm)) parts.push('τ ' + b.threshold_mm.toFixed(2) + ' mm');
    parts.push('last message ' + ago(d.last_message_ms));
    c.facts.textContent = parts.join(' · ');
  } else {
    setInterval95(c.count, null, null, null);
    setInterval95(c.mass, null, null, null);
    c.facts.textContent = 'no batch yet · last message ' + ago(d.last_message_ms);
  }
  renderWarnings(c.warnings, b);
  // The health topic's object; else the one the batch line carries, if any.
  renderHealth(c.health, d.health || (b && b.health && typeof b.health === 'object' ? b.health : null));
  c.rejected.textContent = d.rejected > 0
    ? d.rejected + ' message(s) refused, the last: ' + (d.last_rejection || '') : '';
  if (d.image_version > 0) {
    const src = '/lines/' + encodeURIComponent(d.name) + '/image.jpg?v=' + d.image_version;
    if (c.snapshot.getAttribute('src') !== src) c.snapshot.src = src;
    c.snapshot.hidden = false;
    c.noSnapshot.hidden = true;
  } else {
    c.snapshot.hidden = true;
    c.noSnapshot.hidden = false;
  }
  drawTrend(c.trendCanvas, line.trend);
  drawHistogram(c.histCanvas, c.histNote, b);
}

// ---- charts on canvas -----------------------------------------------------

function prepare(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth || 480, height = canvas.clientHeight || 180;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  const g = canvas.getContext('2d');
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, width, height);
  g.font = '11px sans-serif';
  return { g, width, height };
}

// A round tick step giving about ticks steps over span; whole numbers only
// when integers is set (kernel counts).
function niceStep(span, ticks, integers) {
  const raw = span / ticks, power = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 2.5, 5, 10]) {
    const step = m * power;
    if (raw <= step && (!integers || Number.isInteger(step))) return step;
  }
  return 10 * power;
}

function yAxis(g, box, top, unit, integers) {
  const step = niceStep(top, 4, integers);
  g.strokeStyle = COLOURS.grid;
  g.fillStyle = COLOURS.axis;
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (let v = 0; v <= top + 1e-9; v += step) {
    const y = box.y(v);
    g.beginPath(); g.moveTo(box.left, y); g.lineTo(box.right, y); g.stroke();
    g.fillText(v.toFixed(Number.isInteger(step) ? 0 : 1) + unit, box.left - 4, y);
  }
}

function drawSeries(g, box, points, value, low, high, colour) {
  const usable = points.filter(p => isNumber(p[value]));
  if (usable.length === 0) return;
  const banded = usable.filter(p => isNumber(p[low]) && isNumber(p[high]));
  if (banded.length > 0) {
    g.beginPath();
    banded.forEach((p, i) => (i ? g.lineTo : g.moveTo).call(g, box.x(p[TREND.T]), box.y(p[high])));
    for (let i = banded.length - 1; i >= 0; --i) g.lineTo(box.x(banded[i][TREND.T]), box.y(banded[i][low]));
    g.closePath();
    g.globalAlpha = 0.18; g.fillStyle = colour; g.fill(); g.globalAlpha = 1;
  }
  g.strokeStyle = colour; g.lineWidth = 2;
  g.beginPath();
  usable.forEach((p, i) => (i ? g.lineTo : g.moveTo).call(g, box.x(p[TREND.T]), box.y(p[value])));
  g.stroke();
  g.fillStyle = colour;
  for (const p of usable) { g.beginPath(); g.arc(box.x(p[TREND.T]), box.y(p[value]), 2.5, 0, 2 * Math.PI); g.fill(); }
  g.lineWidth = 1;
}

function timeRange() {
  let t0 = Infinity;
  for (const line of lines.values()) if (line.trend.length > 0) t0 = Math.min(t0, line.trend[0][TREND.T]);
  let t1 = Date.now() + clockOffsetMs;
  for (const line of lines.values())
    if (line.trend.length > 0) t1 = Math.max(t1, line.trend[line.trend.length - 1][TREND.T]);
  return [Math.min(t0, t1), t1];
}

function drawTrend(canvas, trend) {
  const { g, width, height } = prepare(canvas);
  if (trend.length === 0) {
    g.fillStyle = COLOURS.axis; g.fillText('no batch yet', 50, height / 2);
    return;
  }
  let top = 5;
  for (const p of trend)
    for (const k of [TREND.COUNT, TREND.COUNT_HIGH, TREND.MASS, TREND.MASS_HIGH]) if (isNumber(p[k])) top = Math.max(top, p[k]);
  top = Math.min(100, Math.ceil(top * 1.15 / 5) * 5);
  // One time axis for every card: from the oldest point any line still has
  // to now, so the lines can be compared and a silent line shows its gap.
  const [t0, t1] = timeRange();
  const pad = (t1 - t0) * 0.02 + 500;
  const start = t0 - pad, span = t1 - t0 + 2 * pad;
  const box = { left: 44, right: width - 10, top: 8, bottom: height - 22 };
  box.x = t => box.left + (t - start) / span * (box.right - box.left);
  box.y = v => box.bottom - v / top * (box.bottom - box.top);
  yAxis(g, box, top, ' %', false);
  g.textBaseline = 'top'; g.fillStyle = COLOURS.axis;
  for (let i = 0; i <= 4; ++i) {
    g.textAlign = i === 0 ? 'left' : i === 4 ? 'right' : 'center';
    const t = start + span * i / 4;
    const options = { hour: '2-digit', minute: '2-digit', hourCycle: 'h23' };
    if (span < 10 * 60 * 1000) options.second = '2-digit';
    const label = new Date(t - clockOffsetMs).toLocaleTimeString([], options);
    g.fillText(label, box.x(t), box.bottom + 6);
  }
  drawSeries(g, box, trend, TREND.MASS, TREND.MASS_LOW, TREND.MASS_HIGH, COLOURS.mass);
  drawSeries(g, box, trend, TREND.COUNT, TREND.COUNT_LOW, TREND.COUNT_HIGH, COLOURS.count);
}

function drawHistogram(canvas, note, batch) {
  const { g, width, height } = prepare(canvas);
  const counts = batch && Array.isArray(batch.length_histogram) ? batch.length_histogram.map(Number) : [];
  const bin = batch && isNumber(batch.length_histogram_bin_mm) ? batch.length_histogram_bin_mm : 0;
  if (counts.length === 0 || !(bin > 0)) {
    note.textContent = 'this line sends no length histogram';
    return;
  }
  const tau = isNumber(batch.threshold_mm) ? batch.threshold_mm : null;
  note.textContent = 'bins of ' + bin.toFixed(2) + ' mm' + (tau !== null ? '; red line: τ = ' + tau.toFixed(2) + ' mm, shorter is broken' : '');
  let last = counts.length - 1;
  while (last > 0 && !(counts[last] > 0)) --last;
  const shown = counts.slice(0, last + 1);
  const maxMm = shown.length * bin;
  const most = Math.max(1, ...shown.filter(isNumber));
  const box = { left: 44, right: width - 10, top: 8, bottom: height - 22 };
  box.x = mm => box.left + mm / maxMm * (box.right - box.left);
  box.y = v => box.bottom - v / most * (box.bottom - box.top);
  yAxis(g, box, most, '', true);
  g.fillStyle = COLOURS.bars;
  shown.forEach((n, i) => {
    if (!(n > 0)) return;
    const x0 = box.x(i * bin), x1 = box.x((i + 1) * bin);
    g.fillRect(x0 + 0.5, box.y(n), Math.max(1, x1 - x0 - 1), box.bottom - box.y(n));
  });
  g.fillStyle = COLOURS.axis; g.textAlign = 'center'; g.textBaseline = 'top';
  const step = niceStep(maxMm, 6);
  for (let mm = 0; mm <= maxMm + 1e-9; mm += step) g.fillText(mm.toFixed(0) + ' mm', box.x(mm), box.bottom + 6);
  if (tau !== null && tau <= maxMm) {
    g.strokeStyle = COLOURS.tau; g.lineWidth = 2;
    g.beginPath(); g.moveTo(box.x(tau), box.top); g.lineTo(box.x(tau), box.bottom); g.stroke();
    g.lineWidth = 1;
  }
}

// ---- state from the event stream ------------------------------------------

function upsert(data) {
  let line = lines.get(data.name);
  if (!line) {
    line = { data, trend: [], card: makeCard(data.name) };
    lines.set(data.name, line);
    const container = document.getElementById('lines');
    const names = Array.from(lines.keys()).sort();
    const next = names[names.indexOf(data.name) + 1];
    container.insertBefore(line.card.section, next !== undefined ? lines.get(next).card.section : null);
    document.getElementById('empty').hidden = true;
  }
  line.data = data;
  if (Array.isArray(data.trend)) line.trend = data.trend.slice();
  if (Array.isArray(data.point)) line.trend.push(data.point);
  const oldest = Date.now() + clockOffsetMs - historyMs;
  while (line.trend.length > 0 && line.trend[0][TREND.T] < oldest) line.trend.shift();
  render(line);
  // The time axis is shared: the other cards' trends move with it.
  if (Array.isArray(data.point))
    for (const other of lines.values()) if (other !== line) drawTrend(other.card.trendCanvas, other.trend);
}

function showBroker(broker) {
  const p = document.getElementById('broker');
  p.textContent = 'broker: ' + broker.message;
  p.className = 'broker ' + (broker.connected ? 'up' : 'down');
  // Without the broker, what the cards show is only as of the last contact.
  document.body.classList.toggle('broker-down', !broker.connected);
}

function connect() {
  const stream = document.getElementById('stream');
  const source = new EventSource('/events');
  source.addEventListener('snapshot', event => {
    const snapshot = JSON.parse(event.data);
    clockOffsetMs = snapshot.now_ms - Date.now();
    historyMs = snapshot.history_hours * 3600 * 1000;
    showBroker(snapshot.broker);
    for (const data of snapshot.lines) upsert(data);
    stream.textContent = 'page: live';
    stream.className = 'stream up';
    document.body.classList.remove('stream-down');
  });
  source.addEventListener('line', event => upsert(JSON.parse(event.data)));
  source.addEventListener('broker', event => showBroker(JSON.parse(event.data)));
  source.onerror = () => {
    stream.textContent = 'page: lost the dashboard, reconnecting';
    stream.className = 'stream down';
    document.body.classList.add('stream-down');
  };
}

window.addEventListener('resize', () => { for (const line of lines.values()) render(line); });
setInterval(() => { for (const line of lines.values()) render(line); }, 15000);
connect();
