/* plateflow web app: 2. The plate layout: assignments sent to the server, undo/redo, presets, files.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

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
