// The microdex lab dashboard: five pages over the dashboard's JSON and Server-Sent
// Events API. No library: tables and SVG charts are drawn here.
'use strict';

const $ = (id) => document.getElementById(id);
const TOKEN_KEY = 'microdex-token';
const SVG_NS = 'http://www.w3.org/2000/svg';
const COLOURS = { sticky: '#d9480f', 'non-sticky': '#1c7ed6' };

// ---- helpers ----

function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
}

// printf's %g (6 significant digits), as the CLI prints amplitudes.
function fmtG(x) { return String(Number(Number(x).toPrecision(6))); }
// `x` with `digits` decimals as the CLI's printf writes it: toFixed rounds an exact
// tie (a half that the double holds exactly, such as a mean of 856.25) up, printf to
// the even digit.
function fixed(x, digits) {
  if (x === null || x === undefined) return '-';
  const v = Number(x);
  const exact = Math.abs(v).toFixed(Math.min(100, digits + 60));  // every digit of the double
  const cut = exact.indexOf('.') + 1 + digits;
  if (/^50*$/.test(exact.slice(cut)) && Number(exact[cut - (digits === 0 ? 2 : 1)]) % 2 === 0) {
    const down = exact.slice(0, digits === 0 ? cut - 1 : cut);
    return (v < 0 && Number(down) !== 0 ? '-' : '') + down;
  }
  return v.toFixed(digits);
}

function authHeaders() {
  const token = sessionStorage.getItem(TOKEN_KEY);
  return token ? { Authorization: 'Bearer ' + token } : {};
}

// Calls the dashboard's API; throws an Error with the server's (or CLI's) message.
async function api(path, options = {}) {
  const response = await fetch(path, options);
  const text = await response.text();
  let body = {};
  try { body = text ? JSON.parse(text) : {}; } catch (e) { body = { error: text }; }
  if (!response.ok) throw new Error(body.error || response.statusText);
  return body;
}

function post(path, body, control) {
  const headers = Object.assign({ 'Content-Type': 'application/json' }, control ? authHeaders() : {});
  return api(path, { method: 'POST', headers, body: JSON.stringify(body || {}) });
}

function showError(id, error) {
  const box = $(id);
  box.hidden = !error;
  box.textContent = error ? String(error.message || error) : '';
}

function table(id, header, rows) {
  const head = header ? '<tr>' + header.map((h) => '<th>' + escapeHtml(h) + '</th>').join('') + '</tr>' : '';
  $(id).innerHTML = head + rows.map((r) => '<tr>' + r.map((c) => '<td>' + escapeHtml(c) + '</td>').join('') + '</tr>').join('');
}

// An uploaded file as the form carries it: its text, or for an image (which JSON
// cannot hold as text) its bytes in base64.
function readFile(input) {
  const file = input.files[0];
  if (!file) return Promise.resolve(null);
  if (!/\.(png|jpe?g)$/i.test(file.name)) return file.text().then((text) => ({ name: file.name, text }));
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve({ name: file.name, base64: reader.result.slice(reader.result.indexOf(',') + 1) });
    reader.onerror = () => reject(reader.error);
    reader.readAsDataURL(file);
  });
}

// The upload fields of the object picker `prefix`-object: one block for the Plan, Maps
// and Studies pages, which take the same objects (an object file, or an image with its
// scale).
function addUploadFields(prefix) {
  $(prefix + '-upload-label').innerHTML =
    `<label>object file <input id="${prefix}-upload" type="file" accept=".json,.svg,.dxf,.png,.jpg,.jpeg"></label>
    <p class="hint">An object file (JSON, SVG, DXF) or an image (PNG, JPEG), whose
      outline is found as <code>microdex contour</code> finds it.</p>
    <label>--um-per-unit (SVG, DXF) <input id="${prefix}-um-per-unit" placeholder="the file's units"></label>
    <label>--um-per-px (image) <input id="${prefix}-um-per-px" placeholder="required for an image"></label>
    <label><input id="${prefix}-dark" type="checkbox" style="width:auto"> --dark-object (image)</label>`;
}

// The form of the object picker `prefix`-object: its "--object" flag and any uploads
// (an image carries its scale; the dashboard checks it, and refuses a scale given to
// another file, as the CLI does).
async function objectForm(prefix, configId) {
  const args = [];
  const files = {};
  const choice = $(prefix + '-object').value;
  if (choice === 'upload') {
    const upload = await readFile($(prefix + '-upload'));
    if (!upload) throw new Error('choose an object file to upload');
    const image = upload.base64 !== undefined;
    const scale = $(prefix + '-um-per-px').value.trim(), dark = $(prefix + '-dark').checked;
    if (image || scale) upload.um_per_px = scale;
    if (image || dark) upload.dark_object = dark;
    files.object = upload;
    args.push('--object', '@object');
    flag(args, 'um-per-unit', $(prefix + '-um-per-unit').value);
  } else {
    args.push('--object', choice);
  }
  if (configId) {
    const config = await readFile($(configId));
    if (config) { files.config = config; args.push('--config', '@config'); }
  }
  return { args, files };
}

function flag(args, name, value) { if (value.trim() !== '') args.push('--' + name, value.trim()); }

function download(anchor, name, text, type) {
  anchor.href = URL.createObjectURL(new Blob([text], { type }));
  anchor.download = name;
}

function svg(tag, attributes, parent) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attributes)) node.setAttribute(k, v);
  if (parent) parent.appendChild(node);
  return node;
}

// The 95 % Wilson score interval of k successes in n trials.
function wilson(k, n) {
  if (n === 0) return [0, 1];
  const z = 1.959963984540054, p = k / n, z2 = z * z;
  const centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const half = (z / (1 + z2 / n)) * Math.sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return [Math.max(0, centre - half), Math.min(1, centre + half)];
}

// ---- token ----

function showTokenState() {
  $('token-state').textContent = sessionStorage.getItem(TOKEN_KEY) ? 'token set (this tab)' : 'no token';
}
$('token-form').addEventListener('submit', (e) => {
  e.preventDefault();
  const value = $('token').value.trim();
  if (value) sessionStorage.setItem(TOKEN_KEY, value); else sessionStorage.removeItem(TOKEN_KEY);
  $('token').value = '';
  showTokenState();
});

// ---- pages ----

const pages = ['studies', 'plan', 'maps', 'stage', 'recordings', 'server'];
let serverTimer = null;

function route() {
  const page = pages.includes(location.hash.slice(1)) ? location.hash.slice(1) : 'studies';
  for (const p of pages) {
    $('page-' + p).hidden = p !== page;
    $('nav-' + p).classList.toggle('active', p === page);
  }
  clearInterval(serverTimer);
  if (page === 'server') { refreshServer(); serverTimer = setInterval(refreshServer, 2000); }
  if (page === 'stage') followDevice();
  if (page === 'studies') refreshJobs();
  document.body.dataset.page = page;
}
window.addEventListener('hashchange', route);

async function fillObjects() {
  let names = ['arbitrary', 'polygon'];
  try {
    const overview = await api('/api/overview');
    if (overview.info && overview.info.builtin_objects) names = overview.info.builtin_objects;
  } catch (e) { /* the server page shows why */ }
  for (const id of ['study-object', 'plan-object', 'maps-object', 'exec-object']) {
    const select = $(id);
    select.innerHTML = names.map((n) => `<option value="builtin:${escapeHtml(n)}">builtin:${escapeHtml(n)}</option>`).join('') +
      (id === 'exec-object' ? '' : '<option value="upload">upload a file…</option>');
    const label = $(id.replace('-object', '-upload-label'));
    if (label && !label.firstChild) addUploadFields(id.replace('-object', ''));
    if (label) select.addEventListener('change', () => { label.hidden = select.value !== 'upload'; });
  }
}

// ---- studies ----

let jobSource = null;
let job = null;  // the study shown: its state, live trials and final report

function resetJob(id) {
  job = { id, info: null, live: new Map(), report: null, events: 0, latencies: [], fractions: [] };
  window.microdexJob = job;  // for tests and benchmarks
  $('job-id').textContent = id;
  $('job-none').hidden = true;
  $('job-view').hidden = false;
  $('final').hidden = true;
  $('live-table').innerHTML = '';
  $('chart-rates').innerHTML = '';
  $('chart-costs').innerHTML = '';
  showError('job-error', null);
}

function openJob(id) {
  if (jobSource) jobSource.close();
  resetJob(id);
  jobSource = new EventSource('/api/jobs/events?id=' + encodeURIComponent(id));
  jobSource.onmessage = (message) => {
    const envelope = JSON.parse(message.data);
    if (!job || job.id !== id) return;
    job.events += 1;
    if (envelope.kind === 'error') { showError('job-error', envelope.data.message); return; }
    const event = envelope.data;
    if (event.emitted_unix_us) job.latencies.push(Date.now() - Number(event.emitted_unix_us) / 1000);
    if (event.state) showState(event.state);
    if (event.trial) addTrial(event.trial);
    if (event.study && event.study.report_json) showReport(JSON.parse(event.study.report_json));
  };
  jobSource.addEventListener('end', () => { jobSource.close(); job.ended = true; document.body.dataset.jobEnded = id; });
}

const FINAL = ['JOB_STATE_SUCCEEDED', 'JOB_STATE_FAILED', 'JOB_STATE_CANCELLED', 'JOB_STATE_INTERRUPTED'];

function showState(info) {
  job.info = info;
  if (info.state === 'JOB_STATE_RUNNING') job.fractions.push(info.fraction_done);
  const state = $('job-state');
  state.textContent = info.state.replace('JOB_STATE_', '').toLowerCase();
  state.className = 'badge ' + info.state;
  $('job-bar').style.width = (100 * info.fraction_done).toFixed(1) + '%';
  $('job-trials').textContent = info.trials_total ? `${info.trials_done}/${info.trials_total} plans` : '';
  const eta = Number(info.eta_seconds);
  $('job-eta').textContent = info.state === 'JOB_STATE_RUNNING' && eta >= 0 ? `ETA ${eta.toFixed(0)} s` : '';
  $('job-cancel').hidden = FINAL.includes(info.state);
  if (info.error) showError('job-error', info.error);
  if (FINAL.includes(info.state)) refreshJobs();
}

function addTrial(trial) {
  const key = `${trial.object}|${trial.condition}|${trial.rotation_deg}`;
  let cell = job.live.get(key);
  if (!cell) {
    cell = { object: trial.object, condition: trial.condition, rotation: trial.rotation_deg, n: 0, converged: 0, costs: [] };
    job.live.set(key, cell);
  }
  cell.n += 1;
  if (trial.status === 'found') { cell.converged += 1; cell.costs.push(trial.cost_um); }
  scheduleDraw();
}

let drawPending = false;
function scheduleDraw() {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(() => { drawPending = false; drawLive(); });
}

function sortedCells() {
  return [...job.live.values()].sort((a, b) => a.object.localeCompare(b.object) || a.rotation - b.rotation || a.condition.localeCompare(b.condition));
}

function drawLive() {
  const cells = sortedCells();
  table('live-table', ['object', 'condition', 'rot', 'done', 'converged', 'rate [95% CI]', 'cost mean'],
    cells.map((c) => {
      const [lo, hi] = wilson(c.converged, c.n);
      const mean = c.costs.length ? c.costs.reduce((a, b) => a + b, 0) / c.costs.length : null;
      return [c.object, c.condition, fmtG(c.rotation), c.n, c.converged,
        `${(100 * c.converged / c.n).toFixed(1)}% [${(100 * lo).toFixed(1)},${(100 * hi).toFixed(1)}]`, fixed(mean, 1)];
    }));
  drawRates(cells);
  drawCosts(cells);
}

// Points of `cells` on an amplitude axis: x for (amplitude, condition).
function layout(cells, width) {
  const rotations = [...new Set(cells.map((c) => c.rotation))].sort((a, b) => a - b);
  const conditions = [...new Set(cells.map((c) => c.condition))].sort();
  const slot = (width - 60) / Math.max(1, rotations.length);
  const x = (c) => 50 + slot * (rotations.indexOf(c.rotation) + (conditions.indexOf(c.condition) + 1) / (conditions.length + 1));
  return { rotations, conditions, slot, x };
}

function axes(root, width, height, top, labels, yText) {
  svg('line', { x1: 50, y1: height - 30, x2: width - 10, y2: height - 30, stroke: '#888' }, root);
  svg('line', { x1: 50, y1: top, x2: 50, y2: height - 30, stroke: '#888' }, root);
  labels.rotations.forEach((r, i) => {
    svg('text', { x: 50 + labels.slot * (i + 0.5), y: height - 12, 'text-anchor': 'middle', 'font-size': 11 }, root).textContent = fmtG(r) + '°';
  });
  yText.forEach(([y, text]) => {
    svg('text', { x: 44, y: y + 4, 'text-anchor': 'end', 'font-size': 10 }, root).textContent = text;
    svg('line', { x1: 50, y1: y, x2: width - 10, y2: y, stroke: '#eee' }, root);
  });
  labels.conditions.forEach((c, i) => {
    svg('rect', { x: 60 + i * 90, y: 2, width: 10, height: 10, fill: COLOURS[c] || '#444' }, root);
    svg('text', { x: 74 + i * 90, y: 11, 'font-size': 11 }, root).textContent = c;
  });
}

function drawRates(cells) {
  const width = 420, height = 240, top = 20;
  const root = svg('svg', { width, height, viewBox: `0 0 ${width} ${height}` });
  const l = layout(cells, width);
  const y = (rate) => height - 30 - rate * (height - 30 - top);
  axes(root, width, height, top, l, [0, 0.25, 0.5, 0.75, 1].map((r) => [y(r), (100 * r) + '%']));
  for (const c of cells) {
    const [lo, hi] = wilson(c.converged, c.n);
    const colour = COLOURS[c.condition] || '#444';
    svg('line', { x1: l.x(c), x2: l.x(c), y1: y(lo), y2: y(hi), stroke: colour, 'stroke-width': 2 }, root);
    svg('circle', { cx: l.x(c), cy: y(c.converged / c.n), r: 4, fill: colour }, root);
  }
  $('chart-rates').replaceChildren(root);
}

function drawCosts(cells) {
  const width = 420, height = 240, top = 20;
  const root = svg('svg', { width, height, viewBox: `0 0 ${width} ${height}` });
  const l = layout(cells, width);
  const all = cells.flatMap((c) => c.costs);
  const max = all.length ? Math.max(...all) * 1.05 : 1;
  const y = (cost) => height - 30 - (cost / max) * (height - 30 - top);
  axes(root, width, height, top, l, [0, 0.5, 1].map((f) => [y(f * max), (f * max).toFixed(0)]));
  for (const c of cells) {
    const colour = COLOURS[c.condition] || '#444';
    c.costs.forEach((cost, i) => {
      const jitter = ((i * 37) % 11 - 5) * 1.2;
      svg('circle', { cx: l.x(c) + jitter, cy: y(cost), r: 2.5, fill: colour, 'fill-opacity': 0.55 }, root);
    });
    if (c.costs.length) {
      const sorted = [...c.costs].sort((a, b) => a - b);
      const median = sorted[Math.floor((sorted.length - 1) / 2)];
      svg('line', { x1: l.x(c) - 9, x2: l.x(c) + 9, y1: y(median), y2: y(median), stroke: '#000', 'stroke-width': 2 }, root);
    }
  }
  $('chart-costs').replaceChildren(root);
}

// The tables of the finished study, as `microdex experiment` prints them.
function showReport(report) {
  job.report = report;
  $('final').hidden = false;
  table('results-table', ['object', 'condition', 'rot', 'converged', 'rate [95% CI]', 'cost mean', 'sd', 'median', 'gaiting', 'no path', 'budget'],
    report.results.map((r) => [r.object, r.condition, fmtG(r.rotation_deg), `${r.converged}/${r.trials}`,
      `${(100 * r.convergence_rate).toFixed(1)}% [${(100 * r.convergence_ci95[0]).toFixed(1)},${(100 * r.convergence_ci95[1]).toFixed(1)}]`,
      fixed(r.cost_mean_um, 1), fixed(r.cost_sd_um, 1), fixed(r.cost_median_um, 1), fixed(r.gaiting_steps_mean, 2),
      r.no_path, r.budget_hit]));
  const percent = (x) => (x === null || x === undefined ? '-' : (100 * x).toFixed(1) + ' %');
  table('paired-table', ['object', 'rot', 'pairs', 'diff mean', 'sd', 'saving mean', 'saving of means'],
    (report.paired || []).map((p) => [p.object, p.rotation_deg === 'all' ? 'all' : fmtG(p.rotation_deg), p.pairs,
      fixed(p.cost_difference_mean_um, 1), fixed(p.cost_difference_sd_um, 1), percent(p.relative_saving_mean), percent(p.saving_of_means)]));
  const base = '/api/jobs/report?id=' + encodeURIComponent(job.id) + '&format=';
  $('dl-json').href = base + 'json';
  $('dl-results').href = base + 'results.csv';
  $('dl-trials').href = base + 'trials.csv';
  $('dl-paired').href = base + 'paired.csv';
}

$('study-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError('study-error', null);
  try {
    const form = await objectForm('study', 'study-config');
    flag(form.args, 'step-um', $('study-step').value);
    flag(form.args, 'rotations', $('study-rotations').value);
    flag(form.args, 'trials', $('study-trials').value);
    flag(form.args, 'seed', $('study-seed').value);
    flag(form.args, 'conditions', $('study-conditions').value);
    flag(form.args, 'max-expansions', $('study-max-expansions').value);
    const info = await post('/api/jobs/start', form, true);
    openJob(info.job_id);
    refreshJobs();
  } catch (error) {
    showError('study-error', error);
  }
});

$('job-cancel').addEventListener('click', async () => {
  try { await post('/api/jobs/cancel?id=' + encodeURIComponent(job.id), {}, true); } catch (error) { showError('job-error', error); }
});

function describeSpec(spec) {
  if (spec.maps) return 'maps of ' + (spec.maps.object.builtin || (spec.maps.object.shape || {}).name || 'object');
  const s = spec.study || {};
  const objects = (s.objects || []).map((o) => o.source || o.object.builtin).join(', ');
  return `${objects}; ${(s.rotations_deg || []).map(fmtG).join(',')} deg x ${s.trials || 50} trials, seed ${s.seed || 0}`;
}

async function refreshJobs() {
  try {
    const reply = await api('/api/jobs');
    const jobs = reply.jobs || [];
    $('jobs-table').innerHTML = '<tr><th>job</th><th>state</th><th>what</th><th>created</th><th>done</th></tr>' +
      jobs.map((j) => `<tr data-id="${escapeHtml(j.job_id)}"><td class="mono">${escapeHtml(j.job_id)}</td>` +
        `<td><span class="badge ${j.state}">${escapeHtml(j.state.replace('JOB_STATE_', '').toLowerCase())}</span></td>` +
        `<td>${escapeHtml(describeSpec(j.spec))}</td><td>${new Date(Number(j.created_unix_ms)).toLocaleString()}</td>` +
        `<td>${(100 * j.fraction_done).toFixed(0)}%</td></tr>`).join('');
    for (const row of $('jobs-table').querySelectorAll('tr[data-id]')) {
      row.addEventListener('click', () => { location.hash = '#studies'; openJob(row.dataset.id); });
    }
  } catch (error) {
    $('jobs-table').innerHTML = '<tr><td class="error">' + escapeHtml(error.message) + '</td></tr>';
  }
}
$('jobs-refresh').addEventListener('click', refreshJobs);

// ---- plan ----

// The summary rows of one plan, as `microdex plan` prints it.
function planRows(answer, p) {
  const rows = [['object', `${answer.object} (${answer.spec})`], ['status', p.status],
    ['rotation', `requested ${fixed(p.rotation_deg_requested, 2)} deg, reached ${fixed(p.rotation_deg_reached, 2)} deg`]];
  if (p.status === 'found') {
    rows.push(['cost', fixed(p.cost_um, 3) + ' um'],
      ['steps', `${p.roll_steps} rolls, ${p.add_steps} adds, ${p.readd_steps} re-adds, ${p.remove_steps} removes (${p.gaiting_steps} gaiting steps)`],
      ['margin', Number(p.min_margin).toPrecision(4)]);
  }
  if (p.reason) rows.push(['reason', p.reason]);
  rows.push(['search', `${p.expansions} expansions, ${Number(p.seconds).toPrecision(3)} s`], ['maps', answer.cache_tier]);
  return rows;
}

function showPlan(answer) {
  const p = answer.plan;
  table('plan-summary', null, planRows(answer, p));
  $('plan-summary').dataset.cost = p.status === 'found' ? fixed(p.cost_um, 3) : '';
  $('plan-storyboard').innerHTML = answer.storyboard_svg || '';
  $('plan-animation').srcdoc = answer.animation_html || '';
  $('plan-downloads').hidden = false;
  download($('plan-dl-json'), 'plan.json', JSON.stringify(p, null, 2), 'application/json');
  download($('plan-dl-csv'), 'trajectory.csv', answer.trajectory_csv || '', 'text/csv');
}

// Two plans side by side: the table and the figure of `microdex plan --compare` (drawn
// by the dashboard as the CLI draws it), and each side's animation.
function showComparison(answer) {
  $('plan-compare-object').textContent = `${answer.object} (${answer.spec})`;
  const [header, ...rows] = answer.comparison_rows;
  table('plan-compare-table', header, rows);
  $('plan-comparison').innerHTML = answer.comparison_svg;
  answer.sides.forEach((side, i) => {
    const p = side.plan;
    $(`plan-side-${i}-title`).textContent = `${side.label}: ` +
      (p.status === 'found' ? `cost ${fixed(p.cost_um, 3)} um` : p.status) + ` (maps: ${side.cache_tier})`;
    $(`plan-side-${i}-title`).dataset.cost = p.status === 'found' ? fixed(p.cost_um, 3) : '';
    $(`plan-side-${i}-animation`).srcdoc = side.animation_html || '';
    download($(`plan-side-${i}-json`), `plan_${side.label}.json`, JSON.stringify(p, null, 2), 'application/json');
    download($(`plan-side-${i}-csv`), `trajectory_${side.label}.csv`, side.trajectory_csv || '', 'text/csv');
  });
}

function clearPlan() {
  $('plan-summary').innerHTML = '';
  $('plan-summary').dataset.cost = '';
  $('plan-storyboard').innerHTML = '';
  $('plan-animation').srcdoc = '';
  $('plan-downloads').hidden = true;
  $('plan-compare-table').innerHTML = '';
  $('plan-comparison').innerHTML = '';
  for (const i of [0, 1]) {
    $(`plan-side-${i}-title`).textContent = '';
    $(`plan-side-${i}-title`).dataset.cost = '';
    $(`plan-side-${i}-animation`).srcdoc = '';
  }
}

$('plan-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError('plan-error', null);
  clearPlan();
  const comparing = $('plan-compare').value.trim() !== '';
  $('plan-single').hidden = comparing;
  $('plan-compared').hidden = !comparing;
  $('plan-summary').innerHTML = '<tr><td>planning…</td></tr>';
  try {
    const form = await objectForm('plan', 'plan-config');
    flag(form.args, 'step-um', $('plan-step').value);
    flag(form.args, 'rotate', $('plan-rotate').value);
    flag(form.args, 'start', $('plan-start').value);
    flag(form.args, 'compare', $('plan-compare').value);
    const config2 = await readFile($('plan-config2'));
    if (config2) form.files.config2 = config2;
    const answer = await post('/api/plan', form, false);
    if (answer.sides) showComparison(answer); else showPlan(answer);
  } catch (error) {
    clearPlan();
    showError('plan-error', error);
  }
});

// ---- maps ----

$('maps-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError('maps-error', null);
  $('maps-summary').innerHTML = '<tr><td>computing…</td></tr>';
  try {
    const form = await objectForm('maps', null);
    flag(form.args, 'step-um', $('maps-step').value);
    form.slice_sample = Number($('maps-slice').value || 0);
    const m = await post('/api/maps', form, false);
    const sizes = (map) => Object.entries(map || {}).map(([k, v]) => `k=${k}: ${v}`).join(', ');
    table('maps-summary', null, [['object', m.object], ['samples', `${m.samples} at step ${m.step_um} um`],
      ['|M_k|', sizes(m.m)], ['|D_k|', sizes(m.d)], ['|I_k|', sizes(m.i)],
      ['from', m.cache_tier], ['bytes', m.bytes], ['computed in', `${Number(m.seconds).toFixed(2)} s`]]);
    $('maps-m2').src = 'data:image/png;base64,' + m.m2_png;
    $('maps-d3').src = 'data:image/png;base64,' + m.d3_png;
  } catch (error) {
    $('maps-summary').innerHTML = '';
    showError('maps-error', error);
  }
});

// ---- stage ----

let deviceSource = null;
const stage = { pose: null, poses: 0, outline: null, plan: null, goal: null, result: null, start: null, execution: null, progressEvents: 0 };
window.microdexStage = stage;

function followDevice() {
  if (deviceSource) return;
  deviceSource = new EventSource('/api/device/events');
  deviceSource.onmessage = (message) => {
    const envelope = JSON.parse(message.data);
    const d = envelope.data;
    if (envelope.kind === 'watch' || envelope.kind === 'execute') {
      if (d.pose) addPose(d.pose);
      // Any client's execution, through the dashboard's one device watch (the execute
      // stream of the page's own execution carries the same events).
      if (d.execution && envelope.kind === 'watch') addProgress(d.execution);
      if (d.goal) stage.goal = d.goal;
      if (d.plan && d.plan.plan) stage.plan = d.plan.plan;
      if (d.result) stage.result = d.result;
    } else if (envelope.kind === 'execution_start') {
      stage.outline = d.outline;
      stage.start = null;
      stage.result = null;
    } else if (envelope.kind === 'execution_end') {
      if (d.code !== 0) showError('stage-error', 'execution: ' + d.message);
    } else if (envelope.kind === 'estop') {
      stage.estop = d.released ? 'released' : 'latched';
    } else if (envelope.kind === 'device_error') {
      showError('stage-error', 'device: ' + d.message);
    }
    drawStage();
  };
}

function addPose(pose) {
  stage.pose = pose;
  stage.poses += 1;
  if (stage.start === null) stage.start = pose.theta_deg;
}

// An execution's progress: the figure (drawn by the dashboard, the library's execution
// figure) is fetched again, at most one fetch at a time; the last event's numbers go
// on the figure's element for tests.
let figureFetch = null, figureStale = false;
function addProgress(progress) {
  stage.execution = progress;
  stage.progressEvents += 1;
  refreshExecutionFigure();
}

async function refreshExecutionFigure() {
  if (figureFetch) { figureStale = true; return; }
  const shown = stage.execution;
  figureFetch = fetch('/api/device/execution.svg').then((r) => (r.ok ? r.text() : ''));
  const text = await figureFetch.catch(() => '');
  figureFetch = null;
  const box = $('stage-execution');
  if (text) {
    box.innerHTML = text.replace(/^<\?xml[^>]*>\s*/, '');
    box.dataset.executionId = shown.execution_id;
    box.dataset.tracked = fixed(shown.tracked_deg, 2);
    box.dataset.planned = fixed(shown.planned_deg, 2);
    box.dataset.final = shown.final ? 'yes' : '';
  }
  if (figureStale) { figureStale = false; refreshExecutionFigure(); }
}

// The plan step whose rotation is nearest the tracked rotation (its finger positions).
function nearestStep(rotation) {
  if (!stage.plan || !stage.plan.steps) return null;
  let best = null;
  for (const step of stage.plan.steps) {
    if (!best || Math.abs(Math.abs(step.rotation_deg) - Math.abs(rotation)) < Math.abs(Math.abs(best.rotation_deg) - Math.abs(rotation))) best = step;
  }
  return best;
}

function drawStage() {
  const p = stage.pose;
  const goal = stage.goal;
  const rows = [['poses received', stage.poses]];
  if (p) rows.push(['x, y', `${fixed(p.x_um, 2)}, ${fixed(p.y_um, 2)} um`], ['theta', fixed(p.theta_deg, 2) + ' deg'],
    ['tracking', p.tracking_ok ? `ok (score ${fixed(p.score, 2)})` : 'lost']);
  if (goal) rows.push(['goal', `${goal.goal_id}: ${goal.state.replace('GOAL_STATE_', '').toLowerCase()} ${goal.reason || ''}`], ['progress', fixed(100 * goal.progress, 0) + ' %']);
  if (stage.estop) rows.push(['emergency stop', stage.estop]);
  if (stage.result) rows.push(['result', stage.result.completed ? `completed, tracked ${fixed(stage.result.tracked_final_deg, 2)} deg` : 'not completed: ' + stage.result.reason]);
  table('stage-state', null, rows);
  $('stage-state').dataset.theta = p ? fixed(p.theta_deg, 3) : '';
  $('stage-state').dataset.rotation = p && stage.start !== null ? fixed(p.theta_deg - stage.start, 3) : '';
  $('stage-state').dataset.result = stage.result ? (stage.result.completed ? 'completed' : 'stopped: ' + stage.result.reason) : '';

  const view = $('stage-view');
  view.replaceChildren();
  svg('circle', { cx: 0, cy: 0, r: 2, fill: '#999' }, view);
  if (!p) return;
  const theta = (p.theta_deg * Math.PI) / 180;
  const outline = stage.outline || [];
  // Object-frame points (origin at the object's centroid) turned by the tracked angle,
  // y up as in the figures.
  const place = (x, y) => [x * Math.cos(theta) - y * Math.sin(theta), -(x * Math.sin(theta) + y * Math.cos(theta))];
  if (outline.length) {
    svg('polygon', { points: outline.map((q) => place(q[0], q[1]).join(',')).join(' '), fill: '#cfe3ff', stroke: '#1c7ed6', 'stroke-width': 1.5 }, view);
  } else {
    svg('line', { x1: 0, y1: 0, x2: 60 * Math.cos(theta), y2: -60 * Math.sin(theta), stroke: '#1c7ed6', 'stroke-width': 3 }, view);
  }
  const step = nearestStep(p.theta_deg - (stage.start || 0));
  if (step && step.fingers_object_um) {
    step.fingers_object_um.forEach((f, i) => {
      if (!f || !f.centre_um) return;  // a free finger
      const [fx, fy] = place(f.centre_um.x_um, f.centre_um.y_um);
      svg('circle', { cx: fx, cy: fy, r: 5, fill: '#d9480f' }, view);
      svg('text', { x: fx + 7, y: fy - 7, 'font-size': 10 }, view).textContent = 'F' + i;
    });
  }
}

$('estop').addEventListener('click', async () => {
  try { await post('/api/device/estop', { reason: 'dashboard' }, false); stage.estop = 'latched'; drawStage(); showError('stage-error', null); } catch (error) { showError('stage-error', error); }
});
$('estop-release').addEventListener('click', async () => {
  try { await post('/api/device/estop?release=1', {}, true); stage.estop = 'released'; drawStage(); showError('stage-error', null); } catch (error) { showError('stage-error', error); }
});
$('exec-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError('stage-error', null);
  try {
    const form = { args: ['--object', $('exec-object').value], files: {}, mode: $('exec-mode').value };
    if ($('exec-speed').value.trim() !== '') form.speed_um_s = Number($('exec-speed').value);
    flag(form.args, 'rotate', $('exec-rotate').value);
    await post('/api/device/execute', form, true);
  } catch (error) { showError('stage-error', error); }
});

// ---- recordings ----

// A recording chosen by the viewer, read by the dashboard with the reader of
// `microdex replay` (its --json summary, and its figure); the errors per plan step
// drawn here.
$('recording-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError('recording-error', null);
  for (const id of ['recording-summary', 'recording-steps', 'recording-figure', 'recording-errors']) $(id).innerHTML = '';
  window.microdexRecording = null;
  try {
    const file = await readFile($('recording-file'));
    if (!file) throw new Error('choose a recording file');
    const answer = await post('/api/recording', { args: ['@recording'], files: { recording: file } }, false);
    showRecording(answer);
  } catch (error) {
    showError('recording-error', error);
  }
});

function showRecording(answer) {
  const r = answer.summary;
  window.microdexRecording = r;  // for tests
  table('recording-summary', null, [['recording', `${r.recording} (format version ${r.version})`],
    ['scenario', `${r.scenario || '(not given by the executor)'} [${r.execution_id}]`],
    ['device', `${r.device_id}, stage ${r.stage_driver}`], ['object', `${r.object_name} (id ${r.object_id.slice(0, 16)}…)`],
    ['hand', `${r.hand_digest.slice(0, 16)}… (${r.fingers} fingers)`],
    ['requested', fixed(r.requested_deg, 2) + ' deg'], ['planned', fixed(r.planned_reached_deg, 2) + ' deg'],
    ['tracked', `${fixed(r.tracked_final_deg, 2)} deg (${fixed(r.error_vs_planned_percent, 2)} % off the plan, ` +
      `${fixed(r.error_vs_requested_percent, 2)} % off the request)`],
    ['ended', `${r.state}${r.reason ? ': ' + r.reason : ''} (${r.goals} goals, ${fixed(r.duration_s, 2)} s)`],
    ['frames', `${r.frames} tracked, ${r.frames_lost} lost, ${r.frames_missing} missing`],
    ['following', `largest error ${fixed(r.max_following_error_um, 3)} um`]]);
  $('recording-figure').innerHTML = answer.figure_svg.replace(/^<\?xml[^>]*>\s*/, '');
  table('recording-steps', ['step', 'goal', 't_s', 'planned_deg', 'tracked_deg', 'error_deg'],
    r.steps.map((e) => [e.step, e.goal_id, fixed(e.t_s, 2), fixed(e.planned_deg, 2), fixed(e.tracked_deg, 2), fixed(e.error_deg, 2)]));
  drawStepErrors(r.steps);
}

// The error at the end of each plan step as bars around zero.
function drawStepErrors(steps) {
  const width = 520, height = 180, mid = height / 2;
  const root = svg('svg', { width, height, viewBox: `0 0 ${width} ${height}` });
  const largest = Math.max(1e-9, ...steps.map((e) => Math.abs(e.error_deg)));
  const slot = (width - 60) / Math.max(1, steps.length);
  svg('line', { x1: 50, y1: mid, x2: width - 10, y2: mid, stroke: '#888' }, root);
  for (const [y, text] of [[14, fixed(largest, 2)], [mid, '0'], [height - 14, fixed(-largest, 2)]]) {
    svg('text', { x: 44, y: y + 4, 'text-anchor': 'end', 'font-size': 10 }, root).textContent = text;
  }
  steps.forEach((e, i) => {
    const h = (Math.abs(e.error_deg) / largest) * (mid - 14);
    svg('rect', { x: 50 + slot * i + slot * 0.15, width: slot * 0.7, y: e.error_deg >= 0 ? mid - h : mid, height: Math.max(h, 0.5),
      fill: e.error_deg >= 0 ? '#d9480f' : '#1c7ed6' }, root);
    if (steps.length <= 30) {
      svg('text', { x: 50 + slot * (i + 0.5), y: height - 2, 'text-anchor': 'middle', 'font-size': 9 }, root).textContent = e.step;
    }
  });
  $('recording-errors').replaceChildren(root);
}

// ---- server ----

async function refreshServer() {
  try {
    const o = await api('/api/overview');
    const info = o.info || {};
    const limits = info.limits || {};
    table('server-info', null, [['health', o.health], ['version', info.version || (info.error || '')], ['model', info.model_version || ''],
      ['authentication', info.auth_required ? 'bearer tokens required' : 'none'], ['TLS', info.tls ? 'yes' : 'no'],
      ['max expansions', limits.max_expansions || ''], ['max seconds', limits.max_seconds || '']]);
    const load = o.load || {};
    table('server-load', null, [['replica', load.replica || ''], ['workers busy', `${load.workers_busy || 0} of ${load.workers || 0}`],
      ['queued', `${load.queued || 0} of ${load.queue_capacity || 0}`], ['jobs running', load.jobs_running || 0], ['jobs kept', load.jobs_kept || 0]]);
    const cache = o.cache || {};
    const entries = cache.entries || [];
    const memory = entries.filter((e) => e.in_memory).length, disk = entries.filter((e) => e.on_disk).length;
    $('server-cache').innerHTML = `<tr><td colspan="6">memory ${memory} entries (${cache.memory_bytes || 0} of ${cache.memory_budget_bytes || 0} bytes), disk ${disk} entries</td></tr>`;
    table('server-cache', ['map key', 'object', 'samples', 'bytes', 'memory', 'disk'],
      entries.map((e) => [e.map_key.slice(0, 16) + '…', e.object_name, e.samples, e.bytes, e.in_memory ? 'yes' : '', e.on_disk ? 'yes' : '']));
    $('server-cache').insertAdjacentHTML('afterbegin', `<caption>memory: ${memory} entries, ${cache.memory_bytes || 0} of ${cache.memory_budget_bytes || 0} bytes; disk: ${disk} entries</caption>`);
  } catch (error) {
    table('server-info', null, [['error', error.message]]);
  }
}

showTokenState();
fillObjects();
route();
