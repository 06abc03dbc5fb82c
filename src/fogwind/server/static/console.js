// fogwind console: a client of the machine server's JSON-RPC API (/websocket).
// It subscribes to the status (changed fields only) and the signal history, and sends the
// operator's commands. Charts are Chart.js (vendored); nothing here draws a chart by hand.
"use strict";

const STATES = ["OFF", "PASSIVE", "ACTIVE", "RIDE", "RIDE_PREP", "RIDE_ACTIVE"];
const HISTORY_KEEP_S = 1800;
const $ = (id) => document.getElementById(id);

const app = {
  ws: null, nextId: 1, pending: new Map(), role: null, status: {}, history: null,
  jobId: null, job: null, selectedLine: null, retry: 500, chartsDue: false, coilKey: "", runsKey: "",
};

// ---------------------------------------------------------------- connection
function connect() {
  const ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/websocket`);
  app.ws = ws;
  ws.onopen = async () => {
    app.retry = 500;
    setConn(true);
    try {
      const info = await call("server.info");
      app.role = info.role;
      $("role").textContent = info.role ? `as ${info.role}` : "not logged in";
      $("login").hidden = !!info.role;
      document.body.dataset.role = info.role || "";
      if (!info.role) { banner("offline", "NOT LOGGED IN", "open the login link the server printed"); return; }
      const sub = await call("status.subscribe", { rate_hz: 10, history: true, max_points: 100 });
      app.status = sub.status;
      app.history = fromHistory(sub.history);
      app.chartsDue = true;   // the history the server holds, drawn at once (also at idle, after a reload)
      render();
      refreshRuns();
    } catch (e) { note(`connect: ${e.message}`); }
  };
  ws.onmessage = (ev) => {
    const msg = JSON.parse(ev.data);
    if (Array.isArray(msg)) { msg.forEach(answer); return; }
    if (msg.method === "status.update") { update(msg.params); return; }
    answer(msg);
  };
  ws.onclose = () => {
    setConn(false);
    for (const [, p] of app.pending) p.reject(new Error("connection lost"));
    app.pending.clear();
    banner("offline", "RECONNECTING", "the connection to the machine server was lost; reconnecting by itself…");
    setTimeout(connect, app.retry);
    app.retry = Math.min(app.retry * 2, 5000);
  };
}

function answer(msg) {
  const p = app.pending.get(msg.id);
  if (!p) return;
  app.pending.delete(msg.id);
  if (msg.error) { const e = new Error(msg.error.message); e.data = msg.error.data; e.code = msg.error.code; p.reject(e); }
  else p.resolve(msg.result);
}

function call(method, params = {}) {
  return new Promise((resolve, reject) => {
    if (!app.ws || app.ws.readyState !== WebSocket.OPEN) { reject(new Error("not connected")); return; }
    const id = app.nextId++;
    app.pending.set(id, { resolve, reject });
    app.ws.send(JSON.stringify({ jsonrpc: "2.0", id, method, params }));
  });
}

function setConn(up) {
  $("conn").textContent = up ? "connected" : "offline";
  $("conn").className = "conn " + (up ? "online" : "offline");
}

// ---------------------------------------------------------------- status and history
function merge(target, changes) {
  for (const [k, v] of Object.entries(changes)) {
    if (v === null) delete target[k];
    else if (typeof v === "object" && !Array.isArray(v)) { if (typeof target[k] !== "object" || target[k] === null || Array.isArray(target[k])) target[k] = {}; merge(target[k], v); }
    else target[k] = v;
  }
}

// a changed leaf comes as a value; a whole object that appears comes as its leaves
function update(params) {
  merge(app.status, params.changes || {});
  if (params.history) appendHistory(params.history);
  render();
}

function fromHistory(h) {
  const out = {};
  for (const [k, v] of Object.entries(h)) if (Array.isArray(v)) out[k] = v.slice();
  return out;
}

function appendHistory(h) {
  if (!app.history) { app.history = fromHistory(h); return; }
  for (const [k, v] of Object.entries(h)) if (Array.isArray(v) && app.history[k]) app.history[k].push(...v);
  const t = app.history.t_s;
  if (t.length) {
    const cut = t.findIndex((x) => x >= t[t.length - 1] - HISTORY_KEEP_S);
    if (cut > 0) for (const k of Object.keys(app.history)) app.history[k].splice(0, cut);
  }
  app.chartsDue = true;
}

// ---------------------------------------------------------------- rendering
function banner(state, title, text) {
  $("banner").className = `banner state-${state}`;
  $("banner-state").textContent = title;
  $("banner-text").textContent = text;
}

const fmt = (v, d = 2, unit = "") => (v === null || v === undefined ? "–" : `${Number(v).toFixed(d)}${unit}`);

function render() {
  const s = app.status, m = s.machine || {};
  const titles = { idle: "IDLE", running: "RUNNING", pausing: "PAUSING", paused: "PAUSED", fault: "FAULT",
                   estop: "EMERGENCY STOP", stopping: "STOPPING" };
  banner(m.state || "idle", titles[m.state] || (m.state || "").toUpperCase(), m.message || "");
  for (const u of ["A", "B"]) renderUnit(u, (s.units || {})[u] || {});
  renderFault(m.fault, m.state, s.job);
  renderJobs();
  renderProgram();
  renderProgress();
  renderAxes();
  renderLog(m.log || []);
  renderResumeOffer(s.resumable || []);
  renderReadout();
  noteAlarms(m, s.run || {});
  renderAlarms();
  renderRole();
  if (app.chartsDue) scheduleCharts();
  renderCoil();
  const runsKey = JSON.stringify([(s.run || {}).outcome, (s.jobs || {}).list && s.jobs.list.map((j) => j.state)]);
  if (runsKey !== app.runsKey) { app.runsKey = runsKey; refreshRuns(); }
}

function renderUnit(name, u) {
  const box = $(`unit-${name}`);
  const chips = box.querySelector(".states");
  if (!chips.children.length) for (const st of STATES) { const e = document.createElement("span"); e.textContent = st; e.dataset.state = st; chips.append(e); }
  for (const e of chips.children) e.classList.toggle("on", e.dataset.state === u.state);
  const set = (f, t) => { box.querySelector(`[data-field=${f}]`).textContent = t; };
  set("load_cell_g", fmt(u.load_cell_g, 2, " g"));
  set("set_tension_g", fmt(u.set_tension_g, 1, " g"));
  set("dancer_mm", fmt(u.dancer_mm, 2, " mm"));
  set("where", u.coupled ? (u.clamp ? `coupled at clamp ${u.clamp}` : "on the coupler") : (u.clamp ? `rides, clamp ${u.clamp}` : "–"));
}

function renderFault(fault, state, job) {
  $("fault").hidden = !fault;
  if (!fault) return;
  $("fault-what").textContent = fault.what_happened || "";
  $("fault-todo").textContent = fault.what_to_do || "";
  $("fault-message").textContent = fault.message || "";
  // the faulted job closes its run folder first (the server refuses a clear while a job runs)
  const button = $("clear-faults");
  button.disabled = !(state === "fault" || state === "estop") || !!job;
  button.title = job ? "the stopped job is still closing its run folder" : "";
}

function renderJobs() {
  const jobs = ((app.status.jobs || {}).list) || [];
  const sel = $("job-select");
  const key = JSON.stringify(jobs.map((j) => [j.id, j.name, j.state, j.outcome, j.error]));
  if (sel.dataset.key !== key) {
    sel.dataset.key = key;
    const keep = app.jobId;
    sel.innerHTML = "";
    if (!jobs.length) sel.append(new Option("no program loaded", ""));
    for (const j of jobs) sel.append(new Option(jobLabel(j), j.id));
    const running = app.status.job;
    app.jobId = running || (jobs.some((j) => j.id === keep) ? keep : (jobs.length ? jobs[jobs.length - 1].id : null));
    sel.value = app.jobId || "";
  }
  if (app.status.job && app.jobId !== app.status.job) { app.jobId = app.status.job; sel.value = app.jobId; }
  const info = jobs.find((j) => j.id === app.jobId);
  if (app.job && !jobs.some((j) => j.id === app.job.id)) {   // gone from the server (removed, or a restart): not shown
    app.job = null; app.jobId = info ? app.jobId : null; app.coilKey = "";
    drawListing(); $("check-result").textContent = "the program is no longer on the server: load it again";
  }
  if (app.jobId && (!app.job || app.job.id !== app.jobId || (info && info.state !== app.job.state) ||
                    (info && JSON.stringify(info.check) !== JSON.stringify(app.job.check)))) loadJob(app.jobId);
}

async function loadJob(id) {
  if (app.loadingJob === id) return;
  app.loadingJob = id;
  try { app.job = await call("job.get", { job: id }); app.coilKey = ""; drawListing(); renderProgram(); renderCoil(); }
  catch (e) { note(`job.get: ${e.message}`); }
  finally { app.loadingJob = null; }
}

function drawListing() {
  const ol = $("listing");
  ol.innerHTML = "";
  if (!app.job) return;
  const errors = new Map();
  for (const e of ((app.job.check || {}).errors || [])) if (e.file === app.job.name || e.file === app.job.path) errors.set(e.line, e.message);
  app.job.text.split("\n").forEach((line, i) => {
    const li = document.createElement("li");
    li.textContent = line || " ";
    li.dataset.line = i + 1;
    if (errors.has(i + 1)) { li.classList.add("error"); li.title = errors.get(i + 1); }
    li.onclick = () => { app.selectedLine = i + 1; for (const x of ol.children) x.classList.toggle("selected", x === li); renderProgram(); };
    ol.append(li);
  });
  if (app.job.text.endsWith("\n")) ol.lastChild && ol.lastChild.remove();
  const check = app.job.check;
  const res = $("check-result");
  if (!check) res.textContent = "not checked yet";
  else if (check.ok) res.textContent = `checked: ${check.steps} commands, ${check.stage === "dry_run" ? "no refusals in the dry run" : check.stage}`;
  else res.innerHTML = "";
  if (check && !check.ok) for (const e of check.errors) { const d = document.createElement("div"); d.className = "error-text"; d.textContent = `${e.file}:${e.line}:${e.col}: ${e.message}`; res.append(d); }
}

function renderProgram() {
  const s = app.status, it = s.interpreter || {}, state = (s.machine || {}).state;
  const active = app.job && s.job === app.job.id;
  const ol = $("listing");
  let current = null;
  for (const li of ol.children) {
    const on = active && Number(li.dataset.line) === it.main_line;
    li.classList.toggle("current", on);
    if (on) current = li;
  }
  if (current && app.shownLine !== it.main_line) {   // scroll the listing only, never the page
    app.shownLine = it.main_line;
    ol.scrollTop = Math.max(0, current.offsetTop - ol.clientHeight / 2);
  }
  const op = ["operator", "engineer"].includes(app.role);
  const job = app.job, jobState = job ? job.state : null;
  const busy = ["running", "paused", "pausing"].includes(state);
  const homing = (s.machine || {}).homing_required;
  $("start").disabled = !op || !job || busy || app.uploading || !!homing || !(["uploaded", "checked"].includes(jobState) || (jobState === "done" && !job.resume_of)) || state === "fault" || state === "estop";
  $("start").title = app.uploading ? "a program is being uploaded and checked" : (homing || "");
  $("check").disabled = !op || !job || busy || !["uploaded", "checked", "invalid"].includes(jobState) || !!job.resume_of;
  $("pause").disabled = !op || state !== "running";
  $("resume").disabled = !op || state !== "paused";
  $("step").disabled = !op || !(state === "paused" || state === "running");
  $("abort").disabled = !op || !busy;
  $("run-to").disabled = !op || !busy || !app.selectedLine;
  $("run-to").textContent = app.selectedLine ? `Run to line ${app.selectedLine}` : "Run to line";
  const mode = it.mode || document.querySelector("input[name=mode]:checked").value;
  if (busy && it.mode) document.querySelector(`input[name=mode][value=${it.mode}]`).checked = true;
  void mode;
}

function renderProgress() {
  const r = app.status.run || {}, it = app.status.interpreter || {};
  $("progress").value = r.progress || 0;
  if (!r.id) { $("progress-text").textContent = "no run yet"; return; }
  const parts = [];
  if (r.layer) parts.push(`layer ${r.layer} of ${r.layers}, turn ${Math.min(Math.floor(r.layer_turns_done || 0) + 1, r.layer_turns)} of ${r.layer_turns}`);
  parts.push(`${fmt(r.turns, 1)} of ${r.turns_total} turns`);
  if (it.where) parts.push(`at ${it.where} (${it.command})`);
  if (r.eta_wall_s !== null && r.eta_wall_s !== undefined) parts.push(`done at ${clockIn(r.eta_wall_s)}`);
  parts.push(`machine time ${fmt(r.machine_time_s, 1, " s")}`);
  if (r.outcome) parts.push(`outcome: ${r.outcome}`);
  if (r.order) parts.push(`order ${r.order.order_number || "-"}${r.order.operator_note ? ` (${r.order.operator_note})` : ""}`);
  $("progress-text").textContent = parts.join(" · ");
}

function renderAxes() {
  const axes = app.status.axes || {};
  const body = $("axes");
  const key = JSON.stringify(axes);
  if (body.dataset.key === key) return;
  body.dataset.key = key;
  body.innerHTML = "";
  for (const [n, a] of Object.entries(axes)) {
    const tr = document.createElement("tr");
    for (const t of [n, fmt(a.position, 3, ["a", "b"].includes(n) ? " deg" : " mm"), a.homed ? "yes" : "no",
                     a.fault ? "FAULT" : (a.enabled ? "on" : "off")]) { const td = document.createElement("td"); td.textContent = t; tr.append(td); }
    body.append(tr);
  }
}

function renderLog(entries) {
  const ul = $("log");
  const key = entries.length ? entries[entries.length - 1].t_s + entries[entries.length - 1].text : "";
  if (ul.dataset.key === key) return;
  ul.dataset.key = key;
  ul.innerHTML = "";
  for (const e of entries.slice().reverse()) {   // the wall clock of this computer; the machine time beside it
    const li = document.createElement("li");
    const when = e.utc ? new Date(e.utc).toLocaleTimeString() : "";
    li.textContent = `${when} (machine ${fmt(e.t_s, 1)} s) · ${e.kind}: ${e.text}`;
    ul.append(li);
  }
}

function renderResumeOffer(rows) {
  const box = $("resume-offer");
  const offer = rows.filter((r) => r.checkpoint);
  box.hidden = !offer.length;
  if (!offer.length) return;
  const key = JSON.stringify(offer.map((r) => r.id));
  if (box.dataset.key === key) return;
  box.dataset.key = key;
  box.innerHTML = "";
  for (const r of offer) {
    const p = document.createElement("p");
    p.textContent = `Run ${r.id} (${r.program}) was cut short when the server stopped. It can go on from its last checkpoint “${r.checkpoint}” (machine time ${fmt(r.t_s, 1)} s). `;
    const b = document.createElement("button");
    b.className = "op go"; b.textContent = "Resume from checkpoint";
    b.onclick = () => act("runs.resume", { run: r.id });
    p.append(b); box.append(p);
  }
}

async function refreshRuns() {
  if (!app.role) return;
  try {
    const { runs } = await call("runs.list");
    const body = $("runs");
    body.innerHTML = "";
    for (const r of runs) {
      const tr = document.createElement("tr");
      for (const t of [r.id, r.program || "", r.outcome, (r.created_utc || "").replace("T", " ").slice(0, 19)]) { const td = document.createElement("td"); td.textContent = t; tr.append(td); }
      const td = document.createElement("td");
      if (r.report_url) { const a = document.createElement("a"); a.href = r.report_url; a.target = "_blank"; a.textContent = "report"; td.append(a); }
      if (r.resumable && ["operator", "engineer"].includes(app.role)) {
        const b = document.createElement("button"); b.textContent = "Resume"; b.className = "op";
        b.onclick = () => act("runs.resume", { run: r.id }); td.append(" ", b);
      }
      tr.append(td); body.append(tr);
    }
  } catch (e) { note(`runs.list: ${e.message}`); }
  refreshCoils();
}

// ---------------------------------------------------------------- coil records: SPC (coils.spc)
const SPC_COLOURS = ["#1a5fb4", "#e66100", "#26a269", "#9141ac"];
async function refreshCoils() {
  if (!app.role) return;
  let view;
  try { view = await call("coils.spc", { figure: $("coils-figure").value, limit: 50 }); }
  catch (e) { $("coils-note").textContent = e.message; return; }
  $("coils-note").textContent = "";
  $("coils-db").textContent = `(${view.db})`;
  const body = $("coils");
  body.innerHTML = "";
  for (const c of view.coils) {
    const tr = document.createElement("tr");
    for (const t of [c.id, (c.started_utc || "").replace("T", " ").slice(0, 16), c.machine, c.order_number, c.fiber_lot,
                     c.operator, c.outcome, c.defects, c.avg_std_g_max == null ? null : c.avg_std_g_max.toFixed(3), c.verdict]) {
      const td = document.createElement("td"); td.textContent = t == null ? "-" : t; tr.append(td);
    }
    body.append(tr);
  }
  const datasets = [];
  view.charts.forEach((ch, k) => {
    const colour = SPC_COLOURS[k % SPC_COLOURS.length];
    const pts = ch.points.map((p, i) => ({ x: i + 1, y: p.value, id: p.id }));
    datasets.push({ label: `${ch.machine} (${ch.unit})`, data: pts, borderColor: colour, backgroundColor: colour, showLine: true,
                    pointRadius: ch.points.map((p) => (p.outside ? 6 : 3)),
                    pointBackgroundColor: ch.points.map((p) => (p.outside ? "#b3261e" : colour)) });
    const across = (y, name, dash) => ({ label: `${ch.machine} ${name} ${y.toPrecision(4)}`, data: [{ x: 1, y }, { x: pts.length, y }],
                                        borderColor: colour, borderDash: dash, borderWidth: 1, pointRadius: 0, showLine: true });
    datasets.push(across(ch.center, "centre", []));
    if (ch.ucl != null) { datasets.push(across(ch.ucl, "UCL", [6, 4])); datasets.push(across(ch.lcl, "LCL", [2, 3])); }
  });
  if (charts.spc) charts.spc.destroy();
  charts.spc = new Chart($("chart-spc"), {
    type: "scatter", data: { datasets },
    options: { animation: false, maintainAspectRatio: false, plugins: { legend: { labels: { boxWidth: 12, font: { size: 10 } } } },
               scales: { x: { title: { display: true, text: "coil, in the order wound (per machine)" }, ticks: { precision: 0 } },
                         y: { title: { display: true, text: `${view.figure} (${view.unit})` } } } },
  });
}

// ---------------------------------------------------------------- charts (Chart.js)
const charts = {};
function lineChart(canvas, datasets, yTitle) {
  return new Chart($(canvas), {
    type: "line",
    data: { datasets: datasets.map((d) => ({ label: d.label, data: [], borderColor: d.color, borderDash: d.dash || [],
                                                borderWidth: d.width || 1.2, pointRadius: 0, tension: 0 })) },
    options: { animation: false, parsing: false, normalized: true, spanGaps: true, maintainAspectRatio: false,
               plugins: { decimation: { enabled: true, algorithm: "lttb", samples: 600 }, legend: { labels: { boxWidth: 12 } } },
               scales: { x: { type: "linear", title: { display: true, text: "machine time (s)" } }, y: { title: { display: true, text: yTitle } } } },
  });
}

function setupCharts() {
  charts.tension = lineChart("chart-tension", [
    { label: "unit A load cell (g)", color: "#1a5fb4" }, { label: "unit B load cell (g)", color: "#e66100" },
    { label: "A set point (g)", color: "#1a5fb4", dash: [6, 4], width: 1 }, { label: "B set point (g)", color: "#e66100", dash: [6, 4], width: 1 }],
    "tension (g)");
  charts.dancer = lineChart("chart-dancer", [
    { label: "unit A dancer (mm)", color: "#1a5fb4" }, { label: "unit B dancer (mm)", color: "#e66100" }], "dancer position (mm)");
  charts.coil = new Chart($("chart-coil"), {
    type: "scatter",
    data: { datasets: [
      { label: "half A (unit A)", data: [], backgroundColor: "#1a5fb4", pointRadius: 2.5 },
      { label: "half B (unit B)", data: [], backgroundColor: "#e66100", pointRadius: 2.5 },
      { label: "layer being wound", data: [], backgroundColor: "#2ec27e", pointRadius: 3 },
      { label: "still to wind", data: [], backgroundColor: "rgba(0,0,0,0)", borderColor: "#c0c0c0", pointRadius: 2.5 }] },
    options: { animation: false, maintainAspectRatio: false,
               scales: { x: { title: { display: true, text: "axial position from the spool's mid-plane (mm)" } },
                         y: { title: { display: true, text: "radius (mm)" } } } },
  });
}

function scheduleCharts() {
  if (app.chartTimer) return;
  app.chartTimer = setTimeout(() => { app.chartTimer = null; app.chartsDue = false; drawCharts(); }, 250);
}

function drawCharts() {
  const h = app.history;
  if (!h || !h.t_s || !charts.tension) return;
  const t = h.t_s, win = Number($("window").value);
  const last = t.length ? t[t.length - 1] : 0;
  let i0 = 0;
  while (i0 < t.length && t[i0] < last - win) i0++;
  const series = (name) => { const v = h[name], out = []; for (let i = i0; i < t.length; i++) out.push({ x: t[i], y: v[i] }); return out; };
  ["tension_A_g", "tension_B_g", "set_A_g", "set_B_g"].forEach((n, k) => { charts.tension.data.datasets[k].data = series(n); });
  ["dancer_A_mm", "dancer_B_mm"].forEach((n, k) => { charts.dancer.data.datasets[k].data = series(n); });
  for (const c of [charts.tension, charts.dancer]) { c.options.scales.x.min = Math.max(0, last - win); c.options.scales.x.max = last; c.update("none"); }
  document.body.dataset.historyPoints = String(t.length);
}

function renderCoil() {
  if (!charts.coil) return;
  const job = app.job, s = app.status, r = s.run || {}, it = s.interpreter || {};
  if (!job || !job.layers) return;
  const mine = s.job === job.id || r.job === job.id;   // running, or the last run
  const finished = job.state === "done" && job.outcome === "completed";
  const key = JSON.stringify([job.id, mine, it.step, r.layer, Math.floor(r.layer_turns_done || 0), finished]);
  if (key === app.coilKey) return;
  app.coilKey = key;
  const pts = { A: [], B: [], now: [], todo: [] };
  let layersDone = 0;
  for (const L of job.layers) {
    let n = 0, target = null;
    if (finished || (mine && it.step !== null && L.seq < it.step)) { n = L.turns; target = pts[L.unit]; layersDone++; }
    else if (mine && r.layer === L.index && it.step === L.seq) { n = Math.min(L.turns, Math.floor(r.layer_turns_done || 0)); target = pts.now; }
    const x0 = L.x_first_mm === null ? 0 : L.x_first_mm;
    for (let k = 0; k < L.turns; k++) (k < n ? target : pts.todo).push({ x: x0 + L.direction * L.pitch_mm * k, y: L.radius_mm });
  }
  const xs = [], ys = [];
  for (const L of job.layers) {
    const x0 = L.x_first_mm === null ? 0 : L.x_first_mm;
    xs.push(x0, x0 + L.direction * L.pitch_mm * (L.turns - 1));
    ys.push(L.radius_mm);
  }
  const pad = 0.05 * (Math.max(...xs) - Math.min(...xs) || 1);
  Object.assign(charts.coil.options.scales.x, { min: Math.min(...xs) - pad, max: Math.max(...xs) + pad });
  Object.assign(charts.coil.options.scales.y, { min: Math.min(...ys) - 0.2, max: Math.max(...ys) + 0.2 });
  charts.coil.data.datasets[0].data = pts.A;
  charts.coil.data.datasets[1].data = pts.B;
  charts.coil.data.datasets[2].data = pts.now;
  charts.coil.data.datasets[3].data = pts.todo;
  charts.coil.update("none");
  const turns = pts.A.length + pts.B.length + pts.now.length;
  $("coil-text").textContent = `${layersDone} of ${job.layers.length} layers wound${pts.now.length ? ` + ${pts.now.length} turns of layer ${r.layer}` : ""} (${turns} turns drawn)`;
  document.body.dataset.coilTurns = String(turns);
}

function jobLabel(j) {
  const state = j.state === "done" ? `done: ${j.outcome || (j.error ? "error" : "?")}` : j.state;
  const at = j.created_utc ? new Date(j.created_utc).toLocaleTimeString() : "";
  return `${j.name} · ${j.id} · ${at} (${state})`;
}

// a wall-clock time of day, `seconds` from now (with how long that is)
function clockIn(seconds) {
  const at = new Date(Date.now() + seconds * 1000);
  const mins = seconds >= 90 ? `${Math.round(seconds / 60)} min` : `${Math.round(seconds)} s`;
  return `${at.toLocaleTimeString([], { hour: "2-digit", minute: "2-digit" })} (in ${mins})`;
}

function renderReadout() {
  const m = app.status.machine || {}, sh = m.shaft || {}, r = app.status.run || {};
  const active = !!app.status.job;
  $("ro-speed").textContent = fmt(sh.speed_dps, 1, " deg/s");
  $("ro-angle").textContent = fmt(sh.theta_deg, 1, " deg");
  $("ro-layer").textContent = r.layer ? `${r.layer} of ${r.layers}` : (active ? "between layers" : "–");
  $("ro-turn").textContent = r.layer ? `${Math.min(Math.floor(r.layer_turns_done || 0) + 1, r.layer_turns)} of ${r.layer_turns}` : "–";
  $("ro-radius").textContent = fmt(sh.coil_radius_mm, 3, " mm");
  $("ro-turns").textContent = r.id ? `${fmt(r.turns, 1)} of ${r.turns_total}` : "–";
  $("ro-elapsed").textContent = r.machine_time_s === null || r.machine_time_s === undefined ? "–" : duration(r.machine_time_s);
  $("ro-eta").textContent = active && r.eta_wall_s !== null && r.eta_wall_s !== undefined ? clockIn(r.eta_wall_s)
    : (r.outcome ? r.outcome : "–");
}

function duration(s) {
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = Math.floor(s % 60);
  return h ? `${h} h ${m} min` : (m ? `${m} min ${sec} s` : `${sec} s`);
}

// ---------------------------------------------------------------- alarms
// Every fault the status shows becomes an alarm (time, kind, what to do) that stays listed until the
// operator acknowledges it; a new one (and a completed run) sounds and, when allowed, notifies.
const ALARMS_KEY = "fogwind-alarms";
app.alarms = JSON.parse(localStorage.getItem(ALARMS_KEY) || "[]");

function noteAlarms(m, r) {
  // one alarm per fault: from the status showing a fault (of a new kind) until it shows none;
  // its advice is the latest the server gave (kept across a reload, so a reload adds none)
  const f = m.fault, open = localStorage.getItem(ALARMS_KEY + "-open");
  if (f) {
    if (open !== f.kind) {
      app.alarms.unshift({ at: new Date().toISOString(), kind: f.kind, what: "", todo: "", acked: false });
      app.alarms = app.alarms.slice(0, 50);
      localStorage.setItem(ALARMS_KEY + "-open", f.kind);
      signal(`fogwind: ${f.kind}`, f.what_happened || f.message || "");
    }
    const a = app.alarms[0];
    if (a && a.kind === f.kind && (a.what !== (f.what_happened || "") || a.todo !== (f.what_to_do || ""))) {
      a.what = f.what_happened || ""; a.todo = f.what_to_do || "";
    }
    saveAlarms();
  } else if (open !== null && m.state) localStorage.removeItem(ALARMS_KEY + "-open");
  const done = r.id && r.outcome === "completed" ? r.id : null;
  if (done && app.lastCompleted !== undefined && app.lastCompleted !== done) signal("fogwind: coil wound", `run ${done} completed`);
  app.lastCompleted = done || app.lastCompleted || null;
}

function saveAlarms() { localStorage.setItem(ALARMS_KEY, JSON.stringify(app.alarms)); }

function renderAlarms() {
  const box = $("alarms"), list = $("alarm-list");
  box.hidden = !app.alarms.length;
  const key = JSON.stringify(app.alarms.map((a) => [a.at, a.what, a.acked]));
  if (list.dataset.key === key) return;
  list.dataset.key = key;
  list.innerHTML = "";
  const open = app.alarms.filter((a) => !a.acked).length;
  $("alarms-count").textContent = open ? `${open} not acknowledged` : "all acknowledged";
  for (const a of app.alarms) {
    const li = document.createElement("li");
    li.classList.toggle("acked", a.acked);
    const t = document.createElement("span"); t.textContent = new Date(a.at).toLocaleTimeString();
    const k = document.createElement("span"); k.className = "kind"; k.textContent = a.kind;
    const w = document.createElement("span"); w.textContent = `${a.what} ${a.todo}`;
    li.append(t, k, w);
    if (!a.acked) {
      const b = document.createElement("button"); b.textContent = "Acknowledge"; b.className = "ack";
      b.onclick = () => { a.acked = true; saveAlarms(); renderAlarms(); };
      li.append(b);
    }
    list.append(li);
  }
}

function signal(title, body) {
  document.body.dataset.signals = String(Number(document.body.dataset.signals || 0) + 1);
  try {
    const ctx = app.audio || (app.audio = new (window.AudioContext || window.webkitAudioContext)());
    const osc = ctx.createOscillator(), gain = ctx.createGain();
    osc.frequency.value = 880; gain.gain.value = 0.2;
    osc.connect(gain); gain.connect(ctx.destination);
    osc.start(); osc.stop(ctx.currentTime + 0.35);
  } catch (e) { /* no sound device */ }
  if (window.Notification && Notification.permission === "granted") {
    try { new Notification(title, { body }); document.body.dataset.notifications = String(Number(document.body.dataset.notifications || 0) + 1); }
    catch (e) { /* the browser refused */ }
  }
}

// ---------------------------------------------------------------- roles, theme
function renderRole() {
  const op = ["operator", "engineer"].includes(app.role);
  if (op) return;
  const why = app.role ? `needs the operator role (you are ${app.role})` : "log in first";
  for (const el of document.querySelectorAll("button.op, input#upload, #manual-inputs input, #manual-inputs select")) {
    el.disabled = true; el.title = why;
  }
  for (const el of document.querySelectorAll("label.button.op")) { el.classList.add("disabled"); el.title = why; el.setAttribute("aria-disabled", "true"); }
  $("estop").title = `Emergency stop: ${why}; use the machine's own button`;
}

function setTheme(dark) {
  document.documentElement.classList.toggle("dark", dark);
  localStorage.setItem("fogwind-theme", dark ? "dark" : "light");
}

// ---------------------------------------------------------------- the emergency stop
// Sent at once, with no question, by both ways there are: the websocket (when it is up) and an
// HTTP POST (the session cookie), so a dropped websocket does not lose it. When neither reaches
// the server, a red alarm says so: the stop did not happen.
const ESTOP_TIMEOUT_MS = 2000;

function estopOverWebsocket() {
  return new Promise((resolve, reject) => {
    call("machine.estop").then(resolve, reject);
    setTimeout(() => reject(new Error("no answer over the websocket")), ESTOP_TIMEOUT_MS);
  });
}

async function estopOverHttp() {
  const abort = new AbortController();
  const timer = setTimeout(() => abort.abort(), ESTOP_TIMEOUT_MS);
  try {
    const r = await fetch("/jsonrpc", { method: "POST", headers: { "Content-Type": "application/json" }, credentials: "same-origin",
                                        body: JSON.stringify({ jsonrpc: "2.0", id: "estop", method: "machine.estop", params: {} }),
                                        signal: abort.signal });
    const out = await r.json();
    if (out.error) throw new Error(out.error.message);
    return out.result;
  } finally { clearTimeout(timer); }
}

async function emergencyStop() {
  document.body.dataset.estopPressed = String(Number(document.body.dataset.estopPressed || 0) + 1);
  const tries = [estopOverWebsocket(), estopOverHttp()];
  try {
    await Promise.any(tries);
    $("estop-alarm").hidden = true;
    note("machine.estop: the machine was told to stop");
  } catch (e) {
    const why = e.errors ? e.errors.map((x) => x.message).join("; ") : e.message;
    $("estop-alarm-text").innerHTML = "";
    $("estop-alarm-text").append(`The stop did not reach the machine server (${why}). `);
    const b = document.createElement("b");
    b.textContent = "Use the machine's own emergency stop button now.";
    $("estop-alarm-text").append(b);
    $("estop-alarm").hidden = false;
  }
}

// ---------------------------------------------------------------- actions
function note(text) { const res = $("manual-result"); res.textContent = text; }

// a server message for a person: "params.angle_deg: Input should be ..." -> "angle_deg: Input should be ..."
const plainMessage = (text) => String(text).replace(/\bparams\./g, "");

async function act(method, params = {}, where = "manual-result") {
  try {
    const out = await call(method, params);
    $(where).textContent = `${method}: done`;
    $(where).classList.remove("error-text");
    return out;
  } catch (e) {
    $(where).textContent = `${method}: ${plainMessage(e.message)}`;
    $(where).classList.add("error-text");
    return null;
  }
}

function wire() {
  for (const box of document.querySelectorAll(".unit")) {
    box.append($("unit-template").content.cloneNode(true));
    box.querySelector("h2").textContent = `Supply unit ${box.dataset.name}`;
  }
  $("estop").onclick = () => emergencyStop();
  $("estop-alarm-close").onclick = () => { $("estop-alarm").hidden = true; };
  document.addEventListener("keydown", (e) => {   // anywhere in the page, in a text field too
    if (e.key === "Escape" && !e.repeat) { e.preventDefault(); emergencyStop(); }
  }, true);
  $("clear-faults").onclick = () => act("machine.clear_faults");
  $("job-select").onchange = (e) => { app.jobId = e.target.value; app.selectedLine = null; loadJob(app.jobId); };
  $("upload").onchange = async (e) => {
    const files = [...e.target.files];
    const prog = files.find((f) => !f.name.endsWith(".toml"));
    const spec = files.find((f) => f.name.endsWith(".toml"));
    if (!prog) { $("check-result").textContent = "choose a .wind program (and, if its '# coil spec:' line names one, its .toml)"; return; }
    const params = { name: prog.name, text: await prog.text() };
    if (spec) { params.spec_name = spec.name; params.spec_text = await spec.text(); }
    $("check-result").textContent = `uploading and checking ${prog.name}…`;
    app.uploading = true; renderProgram();
    let job;
    try { job = await act("job.upload", params, "check-result"); } finally { app.uploading = false; }
    e.target.value = "";
    if (job) { app.jobId = job.id; loadJob(job.id); }
  };
  $("check").onclick = async () => { $("check-result").textContent = "checking…"; await act("job.check", { job: app.jobId }, "check-result"); loadJob(app.jobId); };
  $("start").onclick = () => act("job.start", { job: app.jobId, mode: document.querySelector("input[name=mode]:checked").value }, "check-result");
  $("pause").onclick = () => act("job.pause", {}, "check-result");
  $("resume").onclick = () => act("job.resume", {}, "check-result");
  $("step").onclick = () => act("job.step", {}, "check-result");
  $("abort").onclick = () => act("job.abort", {}, "check-result");
  $("run-to").onclick = () => act("job.run_to", { line: app.selectedLine }, "check-result");
  for (const r of document.querySelectorAll("input[name=mode]")) r.onchange = () => {
    if (["running", "paused", "pausing"].includes((app.status.machine || {}).state)) act("job.set_mode", { mode: r.value }, "check-result");
  };
  $("home").onclick = () => act("machine.home", { axes: "all" });
  const jog = (sign) => {
    const axis = $("jog-axis").value, raw = $("jog-step").value.trim(), step = Number(raw);
    if (!raw || !Number.isFinite(step) || step === 0) {
      $("manual-result").textContent = `Jog: enter a step first (${["a", "b"].includes(axis) ? "deg" : "mm"}, not zero); nothing moved`;
      $("manual-result").classList.add("error-text");
      return;
    }
    const v = sign * Math.abs(step);
    act("machine.jog", ["a", "b"].includes(axis) ? { axis, angle_deg: v } : { axis, distance_mm: v });
  };
  $("jog-minus").onclick = () => jog(-1);
  $("jog-plus").onclick = () => jog(1);
  for (const st of STATES) $("t-state").append(new Option(st, st));
  $("set-tension").onclick = () => act("machine.set_tension", { unit: $("t-unit").value, tension_g: Number($("t-value").value) });
  $("set-state").onclick = () => act("machine.tension_state", { unit: $("t-unit").value, state: $("t-state").value });
  // the command line: Enter runs it, up and down recall the earlier ones (kept in this browser)
  const MDI_KEY = "fogwind-mdi-history";
  let mdiHistory = JSON.parse(localStorage.getItem(MDI_KEY) || "[]"), mdiAt = mdiHistory.length;
  const runLine = () => {
    const line = $("mdi").value.trim();
    if (!line) return;
    mdiHistory = [...mdiHistory.filter((x) => x !== line), line].slice(-50);
    localStorage.setItem(MDI_KEY, JSON.stringify(mdiHistory));
    mdiAt = mdiHistory.length;
    act("machine.command", { line });
  };
  $("mdi-run").onclick = runLine;
  $("mdi").addEventListener("keydown", (e) => {
    if (e.key === "Enter") { e.preventDefault(); runLine(); }
    else if (e.key === "ArrowUp" && mdiAt > 0) { e.preventDefault(); $("mdi").value = mdiHistory[--mdiAt]; }
    else if (e.key === "ArrowDown") { e.preventDefault(); mdiAt = Math.min(mdiAt + 1, mdiHistory.length); $("mdi").value = mdiHistory[mdiAt] || ""; }
  });
  $("window").onchange = () => drawCharts();
  $("coils-figure").onchange = () => refreshCoils();
  $("theme").onclick = () => setTheme(!document.documentElement.classList.contains("dark"));
  $("notify").onclick = async () => {
    if (window.Notification && Notification.permission !== "granted") await Notification.requestPermission();
    $("notify").textContent = window.Notification && Notification.permission === "granted" ? "Notify: on" : "Notify: sound only";
    signal("fogwind", "notifications on");
  };
  $("logout").onclick = async () => {
    try { await call("auth.logout"); } catch (e) { /* gone already */ }
    location.reload();
  };
  document.addEventListener("keydown", (e) => {   // shortcuts outside text fields (Esc: everywhere, above)
    if (e.ctrlKey || e.metaKey || e.altKey || e.repeat) return;
    const t = e.target;
    if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA" || t.tagName === "BUTTON")) return;
    const state = (app.status.machine || {}).state;
    if (e.key === " ") { e.preventDefault(); if (state === "running") $("pause").click(); else if (state === "paused") $("resume").click(); }
    else if (e.key === "s" || e.key === "S") { if (!$("step").disabled) $("step").click(); }
    else if (e.key === "d" || e.key === "D") $("theme").click();
  });
}

setTheme(localStorage.getItem("fogwind-theme") ? localStorage.getItem("fogwind-theme") === "dark"
         : window.matchMedia("(prefers-color-scheme: dark)").matches);
wire();
setupCharts();
connect();
