/* plateflow web app: protocol chat, plate-layout editor, review, runs.
 *
 * Plain JavaScript, no framework and no build step. Every piece of user or server
 * text is put on the page with textContent (through el() below), never innerHTML,
 * so a protocol containing <script> is shown as text. */
"use strict";

const state = {
  options: null,
  size: 96,
  layouts: {},            // plate size -> layout view from the server
  role: "calibrant",
  drag: null,             // {anchor:[r,c], current:[r,c]} while the mouse is down on the grid
  job: null,              // id of the running translation
  seenEvents: 0,
  run: null,              // the run shown in the review: changes only when the user asks
  submitting: false,      // a Translate request is on its way (a double click starts one job)
  pinned: false,          // the user opened another run while the job runs: keep showing it
  editedFrom: "",         // the run whose text and layout the editor holds, if any
  values: [],             // values the text leaves out, as `translate --set` settings
  undo: [], redo: [],     // layout views before / after each change of the plate
  cursor: [0, 0],         // the keyboard's well on the plate
  anchor: null,           // shift-selection start on the plate
  selection: [],          // wells selected by keyboard or header, waiting for Enter
};
const JOB_KEY = "plateflow.job";
const DRAFT_KEY = "plateflow.draft";

/* ---------- small helpers ---------- */

function el(tag, props, ...children) {
  const node = document.createElement(tag);
  const p = props || {};
  if (p.class) node.className = p.class;
  if (p.text !== undefined && p.text !== null) node.textContent = String(p.text);
  if (p.title) node.title = p.title;
  for (const [k, v] of Object.entries(p.attrs || {})) node.setAttribute(k, v);
  for (const [k, v] of Object.entries(p.on || {})) node.addEventListener(k, v);
  for (const child of children.flat()) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}
const $ = (id) => document.getElementById(id);
function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); return node; }

class ApiError extends Error {
  constructor(kind, message) { super(message); this.kind = kind; }
}

async function api(method, path, body, raw) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers["content-type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(path, init);
  } catch (err) {
    throw new ApiError("ConnectionError", "the plateflow server cannot be reached: is `plateflow serve` still running?");
  }
  const type = response.headers.get("content-type") || "";
  if (!response.ok) {
    let kind = "HTTPError", message = `${response.status} ${response.statusText}`;
    if (type.includes("json")) {
      const data = await response.json();
      if (data && data.error) { kind = data.error.kind; message = data.error.message; }
    }
    throw new ApiError(kind, message);
  }
  return type.includes("json") && !raw ? response.json() : response;
}

function showError(err) {
  $("error-kind").textContent = (err && err.kind ? err.kind : "Error") + ":";
  $("error-message").textContent = err && err.message ? err.message : String(err);
  $("error-panel").hidden = false;
}
function clearError() { $("error-panel").hidden = true; }
function guard(fn) {
  return async (...args) => {
    try { clearError(); await fn(...args); } catch (err) { showError(err); }
  };
}

function duration(seconds) {
  if (seconds === null || seconds === undefined) return "–";
  const s = Math.round(seconds);
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
  if (h) return `${h} h ${m} min`;
  if (m) return `${m} min ${r ? r + " s" : ""}`.trim();
  return `${r} s`;
}
function volume(ul) {
  if (ul === null || ul === undefined) return "–";
  return ul >= 1000 ? `${(ul / 1000).toFixed(ul % 1000 ? 2 : 0)} mL` : `${+ul.toFixed(1)} µL`;
}

/* ---------- views ---------- */

// The URL names what is shown (#/protocol, #/layout, #/review/ID, #/runs, #/runs/ID to
// edit an earlier run), so Back and Forward move between views and a reload returns.
function showView(name) {
  document.querySelectorAll(".tab").forEach((t) => {
    const on = t.dataset.view === name;
    t.classList.toggle("active", on);
    t.setAttribute("aria-selected", on ? "true" : "false");
    t.tabIndex = on ? 0 : -1;
  });
  document.querySelectorAll(".view").forEach((v) => v.classList.toggle("active", v.dataset.view === name));
  if (name === "runs") loadRuns().catch(showError);
  if (name === "layout") requestAnimationFrame(drawGroups);
}

function hashFor(name) {
  if (name === "review" && state.run) return `#/review/${encodeURIComponent(state.run.run_id)}`;
  return `#/${name}`;
}

function switchView(name) { navigate(hashFor(name)); }

function navigate(hash) {
  if (location.hash === hash) route();
  else location.hash = hash;  // a history entry; hashchange routes
}

async function route() {
  const [view, rawId] = location.hash.replace(/^#\/?/, "").split("/");
  const id = rawId ? decodeURIComponent(rawId) : "";
  if (view === "review" && id) {
    if (state.job) state.pinned = true;  // the user chose this review while a job runs
    if (!state.run || state.run.run_id !== id) await openRun(id, { route: false });
    showView("review");
  } else if (view === "runs" && id) {
    await editRun(id);
    showView("protocol");
  } else {
    showView(["protocol", "layout", "review", "runs"].includes(view) ? view : "protocol");
  }
}

/* ---------- 1. protocol chat ---------- */

function fillSelect(select, values, chosen) {
  clear(select);
  for (const v of values) {
    const option = el("option", { text: v.label || v.id, attrs: { value: v.id } });
    if (v.available === false) { option.disabled = true; option.textContent += " (not configured)"; }
    if (v.id === chosen) option.selected = true;
    select.append(option);
  }
}

async function loadOptions() {
  const options = await api("GET", "/api/options");
  state.options = options;
  $("platform-name").textContent = `platform: ${options.platform.id}`;
  $("platform-name").title = options.platform.name;
  fillSelect($("parser"), options.parsers, options.defaults.parser);
  fillSelect($("validator"), options.validators, options.defaults.validator);
}

function updateSize() {
  const bytes = new TextEncoder().encode($("protocol-text").value).length;
  $("protocol-size").textContent = bytes ? `${(bytes / 1024).toFixed(1)} kB` : "";
}

async function loadProtocolFile(event) {
  const file = event.target.files[0];
  event.target.value = "";
  if (!file) return;
  const limit = state.options ? state.options.limits.max_text_bytes : 1000000;
  if (file.size > limit) {
    throw new ApiError("InputError", `${file.name} is ${(file.size / 1e6).toFixed(1)} MB; the limit is ${(limit / 1e6).toFixed(1)} MB (paste the protocol section only)`);
  }
  $("protocol-text").value = await file.text();
  state.protocolName = file.name;
  updateSize();
  saveDraft();
}

function saveDraft() {
  const view = state.layouts[state.size];
  const draft = { text: $("protocol-text").value, name: state.protocolName || "",
    parser: $("parser").value, validator: $("validator").value, attempts: $("attempts").value,
    layout: view && Object.keys(view.cells).length ? view.layout : null, size: state.size,
    editedFrom: state.editedFrom, values: state.values };
  try { localStorage.setItem(DRAFT_KEY, JSON.stringify(draft)); } catch (err) { /* private mode: no draft */ }
}

async function restoreDraft() {
  let draft = null;
  try { draft = JSON.parse(localStorage.getItem(DRAFT_KEY) || "null"); } catch (err) { draft = null; }
  if (!draft) return false;
  await loadInputs({ text: draft.text, name: draft.name, parser: draft.parser, validator: draft.validator,
    attempts: draft.attempts, layout: draft.layout, size: draft.size }, draft.editedFrom, draft.values);
  return true;
}

// Put a run's inputs (or a saved draft) into the editor: text, options and the drawn layout.
async function loadInputs(src, editedFrom, values) {
  $("protocol-text").value = src.text || "";
  state.protocolName = src.name || "";
  const pick = (id, value) => { if (value && [...$(id).options].some((o) => o.value === String(value) && !o.disabled)) $(id).value = String(value); };
  pick("parser", src.parser); pick("validator", src.validator); pick("attempts", src.attempts);
  state.editedFrom = editedFrom || "";
  state.values = values || [];
  if (src.layout && (src.layout.wells || []).length) {
    setLayout(await api("POST", "/api/layout/view", { layout: src.layout }), "layout of the earlier run");
  } else {
    setLayout(await api("POST", "/api/layout/empty", { size: src.size || (src.layout && src.layout.plate ? src.layout.plate.size : 96) }));
  }
  updateSize();
  renderEditing();
}

function renderEditing() {
  const box = $("editing");
  box.hidden = !state.editedFrom && !state.values.length;
  clear(box);
  if (state.editedFrom) box.append(el("span", { text: `Editing a copy of run ${state.editedFrom}: Translate makes a new run linked to it. ` }));
  if (state.values.length) box.append(el("span", { text: `Your values: ${state.values.join("; ")}. ` }));
  box.append(el("button", { class: "link", text: "start fresh", attrs: { type: "button" }, on: { click: () => { state.editedFrom = ""; state.values = []; renderEditing(); saveDraft(); } } }));
}

function currentLayout() {
  const view = state.layouts[state.size];
  if (!view || !Object.keys(view.cells).length) return null;
  return view.layout;
}

function layoutSummary() {
  const view = state.layouts[state.size];
  const used = view ? Object.keys(view.cells).length : 0;
  if (!used) return `none drawn: the whole ${state.size}-well plate is one sample`;
  const parts = Object.entries(view.counts).filter(([, n]) => n).map(([role, n]) => `${n} ${role}`);
  return `${state.size}-well, ${used} wells (${parts.join(", ")})`;
}

function addTurn(node) {
  $("thread-empty").hidden = true;
  $("thread").append(node);
  node.scrollIntoView({ block: "end" });
}

function userTurn(text, parser, validator) {
  const preview = text.length > 1200 ? text.slice(0, 1200) + "\n…" : text;
  return el("div", { class: "turn user" },
    el("div", { class: "turn-head" }, "You", el("span", { class: "muted", text: `parser ${parser} · validator ${validator} · layout: ${layoutSummary()}` })),
    el("pre", { class: "protocol-echo", text: preview, attrs: { tabindex: "0" } }));
}

function findingList(findings) {
  if (!findings || !findings.length) return null;
  return el("ul", { class: "findings" }, findings.map((f) =>
    el("li", { class: f.severity === "error" ? "error" : "" },
      el("span", { class: "where", text: `${f.severity === "warning" ? "warning · " : ""}${f.source} · ${f.criterion} · ${f.location}` }),
      f.message, f.fix ? el("span", { class: "fix", text: ` Fix: ${f.fix}` }) : null)));
}

function attemptTurn(event) {
  const badge = event.passed
    ? el("span", { class: "badge ok", text: "passed" })
    : el("span", { class: "badge bad", text: event.error ? "error" : "failed" });
  const turn = el("div", { class: "turn attempt", attrs: { "data-attempt": event.number } },
    el("div", { class: "turn-head" }, `Attempt ${event.number}`, badge,
      el("span", { class: "muted", text: event.parser ? `parser ${event.parser}` : "" })));
  if (event.feedback) {
    turn.append(el("details", { class: "feedback" }, el("summary", { text: "validator feedback given to this attempt" }), el("pre", { text: event.feedback, attrs: { tabindex: "0" } })));
  }
  if (event.kit_title) turn.append(el("div", { class: "section-title", text: "KIT_TITLE" }), el("div", { text: event.kit_title }));
  if (event.manual) {
    const loads = (event.reservoirs || []).map((r) => el("li", { class: "load", text: `Load reservoir ${r.position}: ${r.reagent}${r.role === "wash" ? " (wash)" : ""}` }));
    turn.append(el("div", { class: "section-title", text: `MANUAL (${event.manual.length} steps, ${loads.length} reservoirs to load)` }),
      el("ol", { class: "manual-steps" }, event.manual.map((m) => el("li", { text: m.text })), loads));
  }
  if (event.instrument) {
    turn.append(el("div", { class: "section-title", text: `INSTRUMENT (${event.instrument.length})` }),
      el("ol", { class: "instrument-steps" }, event.instrument.map((s) =>
        el("li", {}, el("span", { class: "op", text: s.op }), s.summary))));
  }
  if (event.tagged) {
    turn.append(el("details", { class: "tagged" }, el("summary", { text: "tagged text (<KIT_TITLE> / <MANUAL> / <INSTRUMENT>)" }), el("pre", { text: event.tagged, attrs: { tabindex: "0" } })));
  }
  if (event.simulation) {
    const sim = event.simulation;
    turn.append(el("div", { class: "section-title", text: "DIGITAL TWIN" }),
      el("div", { class: sim.ok ? "" : "verdict-bad" },
        sim.ok ? `${sim.commands} commands simulated without a fault` : `rejected: ${rejectionText(sim.rejection)}`));
  }
  if (event.findings && event.findings.length) {
    turn.append(el("div", { class: "section-title", text: `FINDINGS (${event.findings.length})` }), findingList(event.findings));
  } else if (event.validators && event.validators.length) {
    turn.append(el("div", { class: "section-title", text: "VALIDATOR" }),
      el("div", { text: `no findings (${event.validators.join(" + ")}: completeness, parameters, order, physics)` }));
  }
  if (event.error && !(event.findings || []).length) turn.append(el("ul", { class: "findings" }, el("li", { class: "error" }, el("span", { class: "where", text: event.error.kind }), event.error.message)));
  return turn;
}

const OUTCOME = {
  verified: { cls: "ok", mark: "✔", text: "verified: review and approve before running" },
  needs_review: { cls: "warn", mark: "⚠", text: "needs review: acknowledge each warning to approve" },
  refused: { cls: "bad", mark: "✖", text: "refused: nothing can be approved; fix what it lists" },
};
function outcomeOf(run) {
  const v = run.verification || {};
  const key = v.outcome || (run.passed ? "verified" : "refused");
  return { key, label: v.label || key.replace("_", " ").toUpperCase(), ...(OUTCOME[key] || OUTCOME.refused) };
}

function finalTurn(run) {
  const o = outcomeOf(run);
  return el("div", { class: "turn final", attrs: { "data-run": run.run_id } },
    el("div", { class: "turn-head" }, "Result",
      el("span", { class: `badge ${o.cls}`, text: run.outcome }),
      el("span", { class: `badge ${o.cls}`, attrs: { "data-outcome": o.key }, text: o.label }),
      el("span", { class: "muted", text: `run ${run.run_id}: ${o.text}` })),
    run.error ? el("div", { class: "run-error", text: run.error }) : null,
    (run.notes || []).length ? el("ul", { class: "notes" }, run.notes.map((n) => el("li", { text: n }))) : null,
    el("button", { class: "primary", text: "Open review", attrs: { "aria-label": `Open review of run ${run.run_id}` },
      on: { click: guard(() => openRun(run.run_id)) } }));
}

async function translate() {
  if (state.submitting || state.job) return;  // one job per click, however fast the clicks
  const text = $("protocol-text").value;
  if (!text.trim()) throw new ApiError("InputError", "the protocol is empty: paste a procedure or load a text file");
  const body = {
    text, layout: currentLayout(), parser: $("parser").value, validator: $("validator").value,
    attempts: Number($("attempts").value), name: state.protocolName || "",
    values: state.values, edited_from: state.editedFrom,
  };
  state.submitting = true;
  $("translate").disabled = true;
  let job;
  try {
    job = await api("POST", "/api/translate", body);
  } catch (err) {
    $("translate").disabled = false;
    throw err;
  } finally {
    state.submitting = false;
  }
  addTurn(userTurn(text, body.parser, body.validator));
  startFollowing(job.id);
  $("progress").focus();  // the keyboard stays where the news appears
}

function startFollowing(id) {
  state.job = id;
  state.seenEvents = 0;
  state.stage = null;
  state.pinned = false;
  try { sessionStorage.setItem(JOB_KEY, id); } catch (err) { /* no storage: no reattach */ }
  $("translate").disabled = true;
  $("cancel").disabled = false;
  setProgress("queued…", true);
  follow(id);
}

function setProgress(text, running) {
  const p = $("progress");
  p.textContent = text;
  p.classList.toggle("running", !!running);
}

// Long polling: the server answers as soon as the job has news, so nothing waits on a timer.
async function follow(id) {
  let job;
  for (;;) {
    try {
      job = await api("GET", `/api/jobs/${encodeURIComponent(id)}/wait?since=${state.seenEvents}&timeout=20`);
    } catch (err) {
      finishJob(); showError(err); return;
    }
    let stage = null;
    for (const event of job.events) {
      if (event.type === "attempt") addTurn(attemptTurn(event));
      if (event.type === "stage") stage = event;
    }
    state.seenEvents = job.event_count;
    if (stage) state.stage = stage;
    if (job.status !== "queued" && job.status !== "running") break;
    const s = state.stage;
    const text = s ? `attempt ${s.attempt} · ${s.stage}: ${s.message}` : "queued…";
    setProgress(job.cancel_requested ? "cancelling…" : text, true);
  }
  finishJob();
  if (job.status === "done") {
    const run = await api("GET", `/api/runs/${encodeURIComponent(job.result.run_id)}`);
    setProgress(`done: run ${run.run_id} ${outcomeOf(run).label}`);
    addTurn(finalTurn(run));
    if (state.pinned && state.run && state.run.run_id !== run.run_id) {
      // The reviewer opened another run meanwhile: the review keeps showing it.
      addTurn(el("div", { class: "turn note", attrs: { role: "status" }, text: `The review still shows run ${state.run.run_id}, which you opened; open run ${run.run_id} with its button.` }));
    } else {
      state.editedFrom = ""; state.values = []; renderEditing(); saveDraft();
      renderReview(run);
      showView("review");  // shown now, so that focus can land in it
      navigate(hashFor("review"));
      focusReview();
    }
  } else if (job.status === "cancelled") {
    setProgress("cancelled");
    addTurn(el("div", { class: "turn cancelled" }, el("div", { class: "turn-head" }, "Cancelled", el("span", { class: "badge warn", text: "stopped" }))));
  } else {
    setProgress("failed");
    addTurn(el("div", { class: "turn failed" }, el("div", { class: "turn-head" }, "Failed", el("span", { class: "badge bad", text: job.error.kind })), el("div", { text: job.error.message })));
    showError(job.error);
  }
}

function finishJob() {
  state.job = null;
  try { sessionStorage.removeItem(JOB_KEY); } catch (err) { /* nothing kept */ }
  $("translate").disabled = false;
  $("cancel").disabled = true;
}

async function cancelJob() {
  if (!state.job) return;
  await api("POST", `/api/jobs/${encodeURIComponent(state.job)}/cancel`);
  setProgress("cancelling…", true);
}

/* ---------- 2. plate-layout editor ---------- */

function assignment() {
  const num = (id) => ($(id).value === "" ? null : Number($(id).value));
  const spec = {
    role: state.role, replicates: Number($("replicates").value), direction: $("direction").value,
  };
  if (state.role === "calibrant") {
    spec.level_start = num("level-start");
    spec.concentration = num("concentration");
    spec.dilution = num("dilution") || 2;
  }
  if (state.role === "sample" || state.role === "control") {
    spec.prefix = $("prefix").value;
    spec.number_start = num("number-start");
  }
  return spec;
}

async function assignWells(wells) {
  if (!wells.length) return;
  const view = state.layouts[state.size];
  const next = await api("POST", "/api/layout/assign", { layout: view.layout, wells, assignment: assignment() });
  changeLayout(next, `${wells.length} well${wells.length > 1 ? "s" : ""} set to ${state.role} (Ctrl+Z undoes)`);
}

// A change the user makes: kept for undo (Ctrl+Z) and redo (Ctrl+Shift+Z or Ctrl+Y).
function changeLayout(view, message) {
  const before = state.layouts[state.size];
  if (before) state.undo.push(before);
  if (state.undo.length > 100) state.undo.shift();
  state.redo = [];
  setLayout(view);  // the status keeps its reservoir warning; the change is said after it
  if (message) $("layout-status").textContent += ` · ${message}`;
}

function undoLayout(redo) {
  const from = redo ? state.redo : state.undo, to = redo ? state.undo : state.redo;
  const view = from.pop();
  if (!view) { setStatus(redo ? "nothing to redo" : "nothing to undo"); return; }
  to.push(state.layouts[state.size]);
  setLayout(view, redo ? "redone" : "undone");
}

function setStatus(text) { $("layout-status").textContent = text; }

function setLayout(view, message) {
  state.size = view.size;
  state.layouts[view.size] = view;
  document.querySelectorAll("#plate-size button").forEach((b) => {
    const on = Number(b.dataset.size) === view.size;
    b.classList.toggle("on", on);
    b.setAttribute("aria-pressed", on ? "true" : "false");
  });
  $("undo").disabled = !state.undo.length;
  $("redo").disabled = !state.redo.length;
  saveDraft();
  renderPlate();
  const used = Object.keys(view.cells).length;
  // Every layout liquid takes a reservoir position beside the protocol's own reagents.
  const crowded = view.liquids > view.reservoir_positions - 2;
  $("layout-status").classList.toggle("warn-text", crowded);
  $("layout-status").textContent = message || `${used} wells used, ${view.liquids} distinct liquids` +
    (crowded ? ` (the reservoir has ${view.reservoir_positions} reagent positions, shared with the protocol's reagents: pool replicates or use fewer levels)` : "") +
    `; a reagent into every well takes ${groupText(view.groups, view.head_width)}, the layout's liquids ${groupText(view.liquid_groups, view.head_width)}`;
  $("layout-summary").textContent = layoutSummary();
}

function groupText(groups, width) {
  const full = groups.filter((g) => g.length === width).length;
  return `${full} ${width}-channel + ${groups.length - full} single-channel dispenses`;
}

function renderPlate() {
  const view = state.layouts[state.size];
  const plate = clear($("plate"));
  state.cursor = [Math.min(state.cursor[0], view.rows.length - 1), Math.min(state.cursor[1], view.columns - 1)];
  plate.dataset.size = view.size;
  plate.style.setProperty("--cols", view.columns);
  $("layout-title").textContent = `${view.size}-well plate` + (view.layout.name ? ` · ${view.layout.name}` : "");
  // The corner only selects: the whole plate is assigned with Enter or "Assign selection".
  plate.append(el("div", { class: "hdr corner", title: "select the whole plate", text: "✱", on: { click: () => select(allWells(view)) } }));
  for (let c = 1; c <= view.columns; c++) {
    plate.append(el("div", { class: "hdr col-hdr", text: c, title: `column ${c}`, attrs: { "data-col": c },
      on: { click: guard(() => assignWells(view.rows.map((r) => r + c))) } }));
  }
  view.rows.forEach((r, ri) => {
    plate.append(el("div", { class: "hdr row-hdr", text: r, title: `row ${r}`, attrs: { "data-row": r },
      on: { click: guard(() => assignWells(Array.from({ length: view.columns }, (_, i) => r + (i + 1)))) } }));
    for (let c = 1; c <= view.columns; c++) {
      const name = r + c;
      const cell = view.cells[name];
      const picked = state.selection.includes(name), here = state.cursor[0] === ri && state.cursor[1] === c - 1;
      const well = el("div", { class: "well" + (cell ? " " + cell.role : "") + (picked ? " selected" : "") + (here ? " cursor" : ""), attrs: { "data-well": name, "data-r": ri, "data-c": c - 1 } });
      if (cell) {
        well.append(el("span", { class: "lbl", text: cell.label }));
        if (cell.replicate && view.size === 96) well.append(el("span", { class: "rep", text: `r${cell.replicate}` }));
        well.title = `${name}: ${cell.liquid}` + (cell.concentration !== null ? ` (${cell.concentration})` : "") + (cell.replicate ? `, replicate ${cell.replicate}` : "");
      } else {
        well.title = `${name}: empty`;
      }
      plate.append(well);
    }
  });
  renderLegend(view);
  renderInspector();
  requestAnimationFrame(drawGroups);
}

function select(wells) {
  state.selection = wells;
  document.querySelectorAll(".well").forEach((w) => w.classList.toggle("selected", wells.includes(w.dataset.well)));
  $("assign-selection").disabled = !wells.length;
  setStatus(wells.length ? `${wells.length} wells selected: Enter or “Assign selection” sets them to ${state.role}` : "selection cleared");
}

function cursorWell() {
  const view = state.layouts[state.size];
  return view.rows[state.cursor[0]] + (state.cursor[1] + 1);
}

// What one well holds: the inspector beside the plate (and its live text for screen readers).
function renderInspector() {
  const view = state.layouts[state.size];
  const name = cursorWell();
  const cell = view.cells[name];
  const box = clear($("inspector"));
  box.append(el("dt", { text: "well" }), el("dd", { text: name }));
  const rows = cell ? [["role", cell.role], ["liquid", cell.liquid], ["label", cell.label],
    ["concentration", cell.concentration ?? "–"], ["replicate", cell.replicate ?? "–"]] : [["role", "empty"]];
  for (const [k, v] of rows) box.append(el("dt", { text: k }), el("dd", { text: v }));
  document.querySelectorAll(".well.cursor").forEach((w) => w.classList.remove("cursor"));
  const node = document.querySelector(`.well[data-well="${name}"]`);
  if (node) node.classList.add("cursor");
}

function plateKey(event) {
  const view = state.layouts[state.size];
  const key = event.key;
  const moves = { ArrowUp: [-1, 0], ArrowDown: [1, 0], ArrowLeft: [0, -1], ArrowRight: [0, 1] };
  if ((event.ctrlKey || event.metaKey) && key.toLowerCase() === "z") { event.preventDefault(); undoLayout(event.shiftKey); return; }
  if ((event.ctrlKey || event.metaKey) && key.toLowerCase() === "y") { event.preventDefault(); undoLayout(true); return; }
  if (moves[key]) {
    event.preventDefault();
    const [dr, dc] = moves[key];
    if (event.shiftKey && !state.anchor) state.anchor = state.cursor.slice();
    if (!event.shiftKey) state.anchor = null;
    state.cursor = [Math.max(0, Math.min(view.rows.length - 1, state.cursor[0] + dr)),
      Math.max(0, Math.min(view.columns - 1, state.cursor[1] + dc))];
    if (state.anchor) {
      state.drag = { anchor: state.anchor, current: state.cursor };
      const wells = dragWells();
      state.drag = null;
      select(wells);
    } else if (state.selection.length) {
      select([]);
    }
    renderInspector();
    const cell = view.cells[cursorWell()];
    $("plate-live").textContent = `${cursorWell()}: ${cell ? cell.label : "empty"}`;
  } else if (key === "Enter" || key === " ") {
    event.preventDefault();
    const wells = state.selection.length ? state.selection : [cursorWell()];
    state.anchor = null;
    guard(async () => { await assignWells(wells); select([]); })();
  } else if (key === "Escape") {
    state.anchor = null;
    select([]);
  }
}

function allWells(view) {
  return view.rows.flatMap((r) => Array.from({ length: view.columns }, (_, i) => r + (i + 1)));
}

function renderLegend(view) {
  const legend = clear($("legend"));
  for (const role of ["blank", "calibrant", "sample", "control"]) {
    const i = el("i");
    i.style.background = `var(--${role})`;
    legend.append(el("span", {}, i, `${role} ${view.counts[role] || 0}`));
  }
}

function drawGroups() {
  const layer = clear($("group-layer"));
  const view = state.layouts[state.size];
  const mode = $("show-groups").value;
  if (!view || mode === "off") return;
  const groups = mode === "liquids" ? view.liquid_groups : view.groups;
  const origin = $("plate-wrap").getBoundingClientRect();
  for (const group of groups || []) {
    if (view.stride > 1 && group.length > 1) {
      // Channels land every stride-th well: ring each well instead of one box over the gaps.
      for (const w of group) {
        const node = document.querySelector(`.well[data-well="${w}"]`);
        if (!node) continue;
        const r = node.getBoundingClientRect();
        const ring = el("div", { class: "grp" });
        Object.assign(ring.style, { left: `${r.left - origin.left - 2}px`, top: `${r.top - origin.top - 2}px`, width: `${r.width + 4}px`, height: `${r.height + 4}px` });
        layer.append(ring);
      }
      continue;
    }
    const rects = group.map((w) => document.querySelector(`.well[data-well="${w}"]`)).filter(Boolean).map((n) => n.getBoundingClientRect());
    if (!rects.length) continue;
    const left = Math.min(...rects.map((r) => r.left)), top = Math.min(...rects.map((r) => r.top));
    const right = Math.max(...rects.map((r) => r.right)), bottom = Math.max(...rects.map((r) => r.bottom));
    const box = el("div", { class: "grp" + (group.length < view.head_width ? " single" : "") });
    Object.assign(box.style, { left: `${left - origin.left - 3}px`, top: `${top - origin.top - 3}px`, width: `${right - left + 6}px`, height: `${bottom - top + 6}px` });
    layer.append(box);
  }
}

function dragWells() {
  const { anchor, current } = state.drag;
  const view = state.layouts[state.size];
  const [r0, r1] = [Math.min(anchor[0], current[0]), Math.max(anchor[0], current[0])];
  const [c0, c1] = [Math.min(anchor[1], current[1]), Math.max(anchor[1], current[1])];
  const wells = [];
  for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) wells.push(view.rows[r] + (c + 1));
  return wells;
}

function markSelection() {
  const chosen = new Set(state.drag ? dragWells() : []);
  document.querySelectorAll(".well").forEach((w) => w.classList.toggle("selecting", chosen.has(w.dataset.well)));
}

function wellAt(event) {
  const node = event.target.closest ? event.target.closest(".well") : null;
  return node ? [Number(node.dataset.r), Number(node.dataset.c)] : null;
}

function setupPlateMouse() {
  const plate = $("plate");
  plate.addEventListener("mousedown", (event) => {
    const at = wellAt(event);
    if (!at || event.button !== 0) return;
    event.preventDefault();
    state.drag = { anchor: at, current: at };
    markSelection();
  });
  plate.addEventListener("mouseover", (event) => {
    if (!state.drag) return;
    const at = wellAt(event);
    if (at) { state.drag.current = at; markSelection(); }
  });
  document.addEventListener("mouseup", () => {
    if (!state.drag) return;
    const wells = dragWells();
    state.cursor = state.drag.current.slice();
    state.drag = null;
    guard(() => assignWells(wells))();
  });
  plate.addEventListener("keydown", plateKey);
}

function setRole(role) {
  state.role = role;
  document.querySelectorAll("#roles .role").forEach((b) => {
    b.classList.toggle("on", b.dataset.role === role);
    b.setAttribute("aria-pressed", b.dataset.role === role ? "true" : "false");
  });
  document.querySelectorAll(".fields[data-for]").forEach((f) => { f.hidden = !f.dataset.for.split(" ").includes(role); });
  if (role === "control" && !$("prefix").value) $("prefix").placeholder = "QC";
  if (role === "sample") $("prefix").placeholder = "S";
}

async function switchSize(size) {
  if (size === state.size) return;
  if (state.layouts[size]) { setLayout(state.layouts[size]); return; }
  setLayout(await api("POST", "/api/layout/empty", { size }));
}

async function applyPreset() {
  const num = (id) => ($(id).value === "" ? null : Number($(id).value));
  const body = {
    size: state.size, levels: num("preset-levels") || 7, samples: num("preset-samples"),
    replicates: Math.min(3, Number($("replicates").value) || 2), top_concentration: num("concentration"),
    dilution: num("dilution") || 2,
  };
  changeLayout(await api("POST", "/api/layout/preset", body), "preset applied (Ctrl+Z undoes)");
}

async function exportLayout() {
  const view = state.layouts[state.size];
  if (!Object.keys(view.cells).length) throw new ApiError("LayoutError", "the plate is empty: assign some wells before exporting");
  const response = await api("POST", "/api/layout/export", { layout: view.layout });
  saveBlob(await response.blob(), `${view.layout.name || "layout"}.csv`);
}

async function importLayout(event) {
  const file = event.target.files[0];
  event.target.value = "";
  if (!file) return;
  if (file.size > 500000) throw new ApiError("LayoutError", `${file.name} is too large for a layout (${(file.size / 1e6).toFixed(1)} MB)`);
  const csv = await file.text();
  const view = await api("POST", "/api/layout/import", { csv, name: file.name.replace(/\.csv$/i, "") });
  changeLayout(view, `imported ${file.name}: ${Object.keys(view.cells).length} wells`);
}

async function clearLayout() {
  changeLayout(await api("POST", "/api/layout/empty", { size: state.size }), "plate cleared (Ctrl+Z undoes)");
}

/* ---------- 3. review ---------- */

function sourceNode(step) {
  if (!step.source) return el("div", { class: "nosource", text: "no source sentence recorded" });
  const s = step.source;
  return el("div", { class: "source" }, s.before, el("mark", { text: s.match }), s.after);
}

function paramsNode(params) {
  const dl = el("dl", { class: "params" });
  for (const [key, value] of Object.entries(params || {})) dl.append(el("dt", { text: key }), el("dd", { text: value }));
  return dl;
}

function commandBlock(step, rejection) {
  if (!step.commands.length) {
    return el("div", { class: "nosource", text: state.run && state.run.compiled === false ? "not compiled: the compiler refused the protocol (see the verdict)" : "no robot commands (manual or merged step)" });
  }
  return el("ol", { class: "cmds", attrs: { "data-step": step.index, tabindex: "0", "aria-label": `robot commands of step ${typeof step.index === "number" ? step.index + 1 : step.index}` } }, step.commands.map((c) =>
    el("li", { class: rejection && rejection.index === c.index ? "bad" : "", title: `command ${c.index + 1}` },
      el("span", { class: "rule", text: c.rule || "—" }), c.label)));
}

function rejectionText(r) {
  const named = r.step !== null && r.step !== undefined && !String(r.reason).startsWith("step");
  const step = named ? ` (step ${r.step + 1})` : "";
  if (r.index === null || r.index === undefined) return `the compiler refuses${step}: ${r.reason}`;
  return `command ${r.index + 1} ${r.op}${step}: ${r.reason}`;
}

function renderVerdict(run) {
  const box = clear($("verdict"));
  const v = run.verdict;
  if (!v) { box.append(el("span", { class: "big bad", text: "NOT SIMULATED" })); return; }
  const o = outcomeOf(run);
  const text = o.key !== "refused" ? `${o.mark} ${o.label}` : v.ok ? "✖ REFUSED" : "✖ REJECTED";
  box.append(el("span", { class: `big ${o.cls}`, attrs: { "data-verdict": run.passed ? "passed" : "failed", "data-outcome": o.key }, text }));
  if ((run.verification || {}).family) box.append(el("span", { class: "family", text: `assay family: ${run.verification.family}` }));
  if (v.rejection) {
    box.append(el("span", { class: "reason", text: rejectionText(v.rejection) }));
  } else if (!run.passed) {
    box.append(el("span", { class: "reason", text: `validator did not pass it after ${run.attempts.length} attempt(s)` }));
  }
}

// What the compiler chose where the text is silent or the robot cannot do it as written
// (platform defaults and limits, the default layout, samples by hand): shown beside the
// verdict so the reviewer checks them before approving.
function renderAssumptions(run) {
  const box = clear($("assumptions"));
  // A dispense a person does is not an assumption: it is the banner and a manual step.
  const items = (run.assumptions || []).filter((a) => a.source !== "samples by hand");
  box.hidden = !items.length;
  if (!items.length) return;
  box.append(el("div", { class: "title", text: `Assumptions (${items.length}): values the protocol does not state exactly` }),
    el("ul", {}, items.map((a) => el("li", { attrs: { "data-step": a.step } },
      el("span", { class: "source", text: a.source }), a.message))));
}

function renderByHand(run) {
  const box = clear($("by-hand"));
  const hand = run.by_hand || { steps: [], liquids: [] };
  box.hidden = !hand.steps.length;
  if (!hand.steps.length) return;
  const wells = hand.liquids.reduce((n, l) => n + l.wells, 0);
  box.append(el("strong", { text: `You pipette in this run: ${hand.liquids.length} liquids into ${wells} wells by hand. ` }),
    el("ul", {}, hand.steps.map((h) => el("li", { text: h.message }))),
    el("span", { text: "They are listed under “Manual steps (yours)” and in the bill of materials." }));
}

function sourceLine(run, line) {
  const lines = ((run.source || {}).text || "").split("\n");
  return line && line <= lines.length ? lines[line - 1] : "";
}

// Every finding of the final attempt: check id, step, line (quoted), wells and the fix.
function renderFindings(run) {
  const box = clear($("review-findings"));
  const last = (run.attempts || [])[run.attempts.length - 1];
  const findings = last ? last.findings : [];
  const toAck = (run.verification || {}).to_acknowledge || [];
  const acked = new Set((run.verification || {}).acknowledged || []);
  box.hidden = !findings.length && !toAck.length;
  if (box.hidden) return;
  box.append(el("h2", { text: `Findings (${findings.length})` }));
  box.append(el("ul", { class: "findings" }, findings.map((f) => {
    const quote = sourceLine(run, f.line);
    return el("li", { class: f.severity === "error" ? "error" : "", attrs: { "data-check": f.check || f.criterion } },
      el("span", { class: "where", text: [f.severity, f.check || f.criterion, f.step_number ? `step ${f.step_number}` : "", f.line ? `line ${f.line}` : "", (f.wells || []).length ? `wells ${f.wells.join(" ")}` : ""].filter(Boolean).join(" · ") }),
      f.message, f.fix ? el("span", { class: "fix", text: ` Fix: ${f.fix}` }) : null,
      quote ? el("div", { class: "quote" }, el("span", { class: "muted", text: `line ${f.line}: ` }), el("mark", { text: quote })) : null);
  })));
  if (toAck.length) {
    box.append(el("fieldset", { class: "ack" }, el("legend", { text: "Acknowledge each warning to approve" }),
      toAck.map((w, i) => el("label", { class: "ack-item" },
        el("input", { attrs: { type: "checkbox", "data-warning": String(i), ...(acked.has(w) ? { checked: "", disabled: "" } : {}) }, on: { change: updateApprove } }), w))));
  }
}

function acknowledged() {
  const toAck = ((state.run || {}).verification || {}).to_acknowledge || [];
  return [...document.querySelectorAll("#review-findings input[data-warning]")].filter((c) => c.checked).map((c) => toAck[Number(c.dataset.warning)]);
}

function updateApprove() {
  const run = state.run;
  if (!run) return;
  const o = outcomeOf(run);
  const toAck = (run.verification || {}).to_acknowledge || [];
  const ready = o.key === "verified" || (o.key === "needs_review" && acknowledged().length === toAck.length);
  const approve = $("approve");
  approve.disabled = !!run.approval || o.key === "refused" || !ready || !run.digest;
  approve.title = o.key === "refused" ? "a REFUSED run cannot be approved" : ready ? "" : "acknowledge each warning first";
}

function renderValuesForm(run) {
  const step = clear($("value-step"));
  for (const s of run.steps || []) step.append(el("option", { attrs: { value: String(s.index + 1) }, text: `#${s.index + 1} ${s.op}: ${s.summary}` }));
  $("values-box").hidden = !(run.steps || []).length;
  renderValueList();
}

function renderValueList() {
  const list = clear($("value-list"));
  for (const [i, v] of state.values.entries()) {
    list.append(el("li", {}, v, el("button", { class: "link", text: "remove", attrs: { type: "button", "aria-label": `remove ${v}` }, on: { click: () => { state.values.splice(i, 1); renderValueList(); } } })));
  }
  $("values-rerun").disabled = !state.values.length;
}

function addValue() {
  const value = $("value-text").value.trim();
  if (!value) throw new ApiError("InputError", "type the value with its unit, e.g. 100 uL, 30 min, 37 C");
  state.values.push(`${$("value-step").value}.${$("value-param").value}=${value}`);
  $("value-text").value = "";
  renderValueList();
}

async function rerunWithValues() {
  const values = state.values.slice();
  await editRun(state.run.run_id);
  state.values = values;
  renderEditing();
  navigate("#/protocol");
  await translate();
}

function focusReview() {
  requestAnimationFrame(() => $("review-title").focus());
}

function renderReview(run) {
  state.run = run;
  $("review-empty").hidden = true;
  $("review").hidden = false;
  $("review-title").textContent = `Review of run ${run.run_id}` + (run.protocol_name ? ` · ${run.protocol_name}` : "");
  renderVerdict(run);
  renderByHand(run);
  renderAssumptions(run);
  renderFindings(run);
  renderValuesForm(run);
  const figures = clear($("figures"));
  const fig = (label, value) => figures.append(el("div", {}, el("dt", { text: label }), el("dd", { text: value, title: String(value) })));
  fig("outcome", run.outcome);
  fig("kit", run.kit_title || run.protocol_name || "untitled");
  fig("est. run time", duration(run.estimated_time_s));
  fig("commands", run.command_count ?? "–");
  fig("tips", run.bom ? run.bom.tips : "–");
  fig("plan sha256", run.digest ? run.digest.slice(0, 12) : "–");
  updateApprove();
  const o = outcomeOf(run);
  const detail = (run.approvals || [])[run.approvals.length - 1];
  $("approval").textContent = run.approval
    ? `approved by ${run.approval.by} on ${new Date(run.approval.at).toLocaleString()}` + (detail ? ` (${detail.outcome.replace("_", " ")}, plan ${detail.digest.slice(0, 12)}${detail.acknowledged.length ? `, ${detail.acknowledged.length} warning(s) acknowledged` : ""})` : "")
    : o.key === "refused" ? "cannot be approved: the run is REFUSED" : "not approved yet";
  const downloads = clear($("downloads"));
  if ((run.downloads || []).length) {
    downloads.append(el("span", { class: "dl-title", text: run.releasable ?? run.passed ? "Download (verified):" : "Download draft (NOT verified, for review only):" }));
  }
  for (const d of run.downloads || []) {
    downloads.append(el("a", { class: d.verified ? "verified" : "unverified", text: d.label, attrs: { href: d.url, download: d.filename, "data-name": d.name },
      on: { click: (event) => { event.preventDefault(); guard(() => downloadFile(d.url, d.filename))(); } } }));
  }
  const steps = clear($("steps"));
  const rejection = run.verdict ? run.verdict.rejection : null;
  for (const step of run.steps || []) {
    const rejected = rejection && (rejection.index !== null
      ? step.commands.some((c) => c.index === rejection.index) : rejection.step === step.index);
    const warn = step.warnings && step.warnings.length ? el("ul", { class: "warnings" }, step.warnings.map((w) => el("li", { text: w }))) : null;
    steps.append(el("div", { class: "step" + (rejected ? " rejected" : ""), attrs: { "data-step": step.index } },
      el("div", {}, el("div", {}, el("span", { class: "num", text: `#${step.index + 1}` }), el("span", { class: "op", text: step.op }), step.summary), sourceNode(step),
        step.rules && step.rules.length ? el("div", { class: "rules", text: `trigger “${step.trigger}” → rules ${step.rules.map((r) => r.split(" ")[0]).join(", ")}` }) : null, warn),
      paramsNode(step.params),
      commandBlock(step, rejection)));
  }
  if (!(run.steps || []).length) steps.append(el("p", { class: "muted", text: "no instrument steps" }));
  if ((run.other_commands || []).length) {
    steps.append(el("div", { class: "step" },
      el("div", {}, el("span", { class: "op", text: "set-up" }), "commands of no single step"),
      el("div"), commandBlock({ index: "other", commands: run.other_commands }, rejection)));
  }
  renderBom(run.bom, run.by_hand);
  renderDeck(run.deck);
  const manual = clear($("manual"));
  for (const h of (run.by_hand || {}).steps || []) manual.append(el("li", { class: "by-hand", text: `By hand (step ${h.step + 1}): ${h.message}` }));
  for (const m of run.manual || []) manual.append(el("li", { text: m.text }));
  for (const r of run.reservoirs || []) manual.append(el("li", { text: `Load reservoir ${r.position}: ${r.reagent}${r.role === "wash" ? " (wash)" : ""}` }));
  if (!manual.children.length) manual.append(el("li", { class: "muted", text: "none" }));
}

function renderBom(bom, hand) {
  const box = clear($("bom"));
  if (!bom) { box.append(el("p", { class: "muted", text: "not simulated: the protocol was not compiled" })); return; }
  const liquids = (hand || {}).liquids || [];
  if (liquids.length) {
    box.append(el("div", { class: "table-wrap", attrs: { tabindex: "0", role: "region", "aria-label": "liquids you pipette by hand" } }, el("table", { class: "table bom by-hand" },
      el("caption", { text: "Pipetted by you (not in the reservoir)" }),
      el("thead", {}, el("tr", {}, el("th", { text: "Liquid" }), el("th", { text: "Wells" }), el("th", { text: "Volume" }))),
      el("tbody", {}, liquids.map((l) => el("tr", {}, el("td", { text: l.liquid }), el("td", { class: "num", text: l.wells }), el("td", { class: "num", text: volume(l.volume_ul) })))))));
  }
  const body = el("tbody", {}, bom.reservoirs.map((r) => el("tr", {},
    el("td", { class: "num", text: r.position }), el("td", { text: r.liquid }), el("td", { class: "num", text: volume(r.volume_ul) }))));
  box.append(el("table", { class: "table bom" }, el("thead", {}, el("tr", {}, el("th", { text: "Res." }), el("th", { text: "Load" }), el("th", { text: "Volume" }))), body));
  box.append(el("p", { class: "muted", text: `Tips: ${bom.tips}. Volumes include the reservoir dead volume.` }));
}

function renderDeck(deck) {
  const box = clear($("deck"));
  if (!deck) return;
  const wrap = el("div", { class: "deck" });
  for (const d of deck.decks) {
    const xs = d.slots.map((s) => s.x), ys = d.slots.map((s) => s.y);
    // Slots keep their relative positions; columns and rows are squeezed to fit the side panel.
    const colsX = [...new Set(xs)].sort((a, b) => a - b), rowsY = [...new Set(ys)].sort((a, b) => a - b);
    const w = 112, h = 34, gap = 6;
    const area = el("div", { class: "deck-box" });
    area.style.width = `${colsX.length * (w + gap) + gap}px`;
    area.style.height = `${rowsY.length * (h + gap) + gap}px`;
    for (const s of d.slots) {
      const slot = el("div", { class: "slot" + (s.home ? " home" : ""), title: `${d.label} slot ${s.number}: ${s.fixture}` },
        el("span", { class: "n", text: s.number }), s.fixture);
      Object.assign(slot.style, { left: `${gap + colsX.indexOf(s.x) * (w + gap)}px`, top: `${gap + rowsY.indexOf(s.y) * (h + gap)}px`, width: `${w}px`, height: `${h}px` });
      area.append(slot);
    }
    wrap.append(el("div", {}, el("div", { class: "deck-title", text: d.label }), area));
  }
  const grid = el("div", { class: "reservoir-grid" });
  grid.style.gridTemplateColumns = `repeat(${deck.reservoir.columns}, 1fr)`;
  for (const p of deck.reservoir.positions) {
    grid.append(el("div", { class: p.liquid ? "used" : "", title: p.liquid ? `${p.position}: ${p.liquid}` : `${p.position}: empty` },
      el("b", { text: p.position }), p.liquid || (p.wash ? "(wash)" : "")));
  }
  wrap.append(el("div", {}, el("div", { class: "deck-title", text: "Reagent reservoir (slot 5)" }), grid));
  box.append(wrap);
}

async function downloadFile(url, filename) {
  // Fetched rather than followed, so that a refusal shows in the error panel, not as a file.
  const response = await api("GET", url, undefined, true);
  saveBlob(await response.blob(), filename);
}

function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const link = el("a", { attrs: { href: url, download: filename } });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

async function approveRun() {
  const run = state.run;
  const by = $("approver").value.trim();
  if (!by) throw new ApiError("InputError", "type your name in “Approved by” first: the run store records who approved");
  // The request names what the page shows: the server refuses it for another run or plan.
  const updated = await api("POST", `/api/runs/${encodeURIComponent(run.run_id)}/approve`,
    { by, run_id: run.run_id, digest: run.digest, acknowledged: acknowledged() });
  renderReview(updated);
}

/* ---------- 4. runs ---------- */

async function loadRuns() {
  const data = await api("GET", "/api/runs");
  const body = clear($("runs-body"));
  $("runs-empty").hidden = data.runs.length > 0;
  for (const r of data.runs) {
    body.append(el("tr", { attrs: { "data-run": r.run_id } },
      el("td", { text: new Date(r.created).toLocaleString() }),
      el("td", { class: "name", text: r.name || "pasted text", title: `parser ${r.parser} · validator ${r.validator}` }),
      el("td", {}, el("span", { class: `badge ${OUTCOME[r.verification] ? OUTCOME[r.verification].cls : r.passed ? "ok" : "bad"}`, text: r.verification ? r.verification.replace("_", " ") : r.outcome })),
      el("td", { text: r.approved ? "approved" : "—" }),
      el("td", { class: "actions" },
        el("button", { text: "Open", attrs: { type: "button", "aria-label": `Open review of run ${r.run_id} (${r.name || "pasted text"})` }, on: { click: guard(() => openRun(r.run_id)) } }),
        el("button", { text: "Edit", attrs: { type: "button", "aria-label": `Edit and translate again run ${r.run_id} (${r.name || "pasted text"})` }, on: { click: () => navigate(`#/runs/${encodeURIComponent(r.run_id)}`) } }))));
  }
}

// Opening a run is the user's choice: while a job runs, its result will not replace it.
async function openRun(id, options) {
  const run = await api("GET", `/api/runs/${encodeURIComponent(id)}`);
  if (state.job) state.pinned = true;
  renderReview(run);
  showView("review");
  if (!options || options.route !== false) navigate(hashFor("review"));
  focusReview();
}

async function editRun(id) {
  const run = state.run && state.run.run_id === id ? state.run : await api("GET", `/api/runs/${encodeURIComponent(id)}`);
  await loadInputs(run.source, run.run_id, []);
  saveDraft();
}

/* ---------- start ---------- */

function tabKeys(event) {
  const tabs = [...document.querySelectorAll(".tab")];
  const i = tabs.indexOf(event.target);
  const step = { ArrowRight: 1, ArrowLeft: -1 }[event.key];
  if (i < 0 || !step) return;
  const next = tabs[(i + step + tabs.length) % tabs.length];
  next.focus();
  switchView(next.dataset.view);
}

// After a reload: the draft comes back, and a job still running is followed again.
async function reattach() {
  let id = null;
  try { id = sessionStorage.getItem(JOB_KEY); } catch (err) { id = null; }
  if (!id) return;
  let job;
  try {
    job = await api("GET", `/api/jobs/${encodeURIComponent(id)}`);
  } catch (err) {
    finishJob();  // the server restarted: the run, if it finished, is in Runs
    return;
  }
  addTurn(el("div", { class: "turn note", attrs: { role: "status" }, text: `Reconnected to the translation started before the reload (job ${id}).` }));
  startFollowing(job.id);
}

function start() {
  document.querySelectorAll(".tab").forEach((t) => t.addEventListener("click", () => switchView(t.dataset.view)));
  $("tabs").addEventListener("keydown", tabKeys);
  window.addEventListener("hashchange", guard(route));
  $("undo").addEventListener("click", () => undoLayout(false));
  $("redo").addEventListener("click", () => undoLayout(true));
  $("assign-selection").addEventListener("click", guard(async () => { await assignWells(state.selection); select([]); }));
  $("value-add").addEventListener("click", guard(addValue));
  $("values-rerun").addEventListener("click", guard(rerunWithValues));
  $("edit-run").addEventListener("click", () => { if (state.run) navigate(`#/runs/${encodeURIComponent(state.run.run_id)}`); });
  for (const id of ["parser", "validator", "attempts"]) $(id).addEventListener("change", saveDraft);
  $("error-close").addEventListener("click", clearError);
  $("protocol-text").addEventListener("input", () => { state.protocolName = ""; updateSize(); saveDraft(); });
  $("protocol-file").addEventListener("change", guard(loadProtocolFile));
  $("translate").addEventListener("click", guard(translate));
  $("cancel").addEventListener("click", guard(cancelJob));
  $("goto-layout").addEventListener("click", () => switchView("layout"));
  document.querySelectorAll("#roles .role").forEach((b) => b.addEventListener("click", () => setRole(b.dataset.role)));
  document.querySelectorAll("#plate-size button").forEach((b) => b.addEventListener("click", guard(() => switchSize(Number(b.dataset.size)))));
  $("apply-preset").addEventListener("click", guard(applyPreset));
  $("export-layout").addEventListener("click", guard(exportLayout));
  $("layout-file").addEventListener("change", guard(importLayout));
  $("clear-layout").addEventListener("click", guard(clearLayout));
  $("show-groups").addEventListener("change", drawGroups);
  $("approve").addEventListener("click", guard(approveRun));
  $("refresh-runs").addEventListener("click", guard(loadRuns));
  window.addEventListener("resize", () => requestAnimationFrame(drawGroups));
  setupPlateMouse();
  setRole("calibrant");
  guard(async () => {
    await loadOptions();
    if (!(await restoreDraft())) setLayout(await api("POST", "/api/layout/empty", { size: 96 }));
    await route();
    await reattach();
    document.body.dataset.ready = "true";
  })();
}

document.addEventListener("DOMContentLoaded", start);
