/* plateflow web app: 2. The plate grid: drawing, selection by mouse and keyboard, the well inspector,
 * head groups.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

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
      on: { click: guard(() => headerPick(view.rows.map((r) => r + c))) } }));
  }
  view.rows.forEach((r, ri) => {
    plate.append(el("div", { class: "hdr row-hdr", text: r, title: `row ${r}`, attrs: { "data-row": r },
      on: { click: guard(() => headerPick(Array.from({ length: view.columns }, (_, i) => r + (i + 1)))) } }));
    for (let c = 1; c <= view.columns; c++) {
      const name = r + c;
      const cell = view.cells[name];
      const picked = state.selection.includes(name), here = state.cursor[0] === ri && state.cursor[1] === c - 1;
      const well = el("div", { class: "well" + (cell ? " " + cell.role : "") + (picked ? " selected" : "") + (here ? " cursor" : ""), attrs: { "data-well": name, "data-r": ri, "data-c": c - 1 } });
      if (cell) {
        well.append(el("span", { class: "lbl", text: cell.label }));
        if (cell.replicate && view.size === 96) well.append(el("span", { class: "rep", text: `r${cell.replicate}` }));
        if (cell.group) {
          well.classList.add("grouped");
          if (view.size === 96) well.append(el("span", { class: "gname", text: cell.group }));
        }
        well.title = `${name}: ${cell.liquid}` + (cell.concentration !== null ? ` (${cell.concentration_text ?? cell.concentration})` : "") + (cell.replicate ? `, replicate ${cell.replicate}` : "") + (cell.group ? `, group ${cell.group}` : "");
      } else {
        well.title = `${name}: empty`;
      }
      plate.append(well);
    }
  });
  renderLegend(view);
  renderGroups(view);
  selectionButtons();
  renderInspector();
  requestAnimationFrame(drawGroups);
}

// A row or column header assigns it, or selects it while dragging selects.
function headerPick(wells) {
  if (state.dragMode === "select") { select(wells); return; }
  return assignWells(wells);
}

function selectionButtons() {
  const none = !state.selection.length;
  for (const id of ["assign-selection", "name-group", "ungroup"]) $(id).disabled = none;
}

function select(wells) {
  state.selection = wells;
  $("plate").querySelectorAll(".well").forEach((w) => w.classList.toggle("selected", wells.includes(w.dataset.well)));
  selectionButtons();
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
    ["concentration", cell.concentration_text ?? cell.concentration ?? "–"],
    ["dilution", cell.dilution ? `1:${cell.dilution}` : "–"], ["replicate", cell.replicate ?? "–"]] : [["role", "empty"]];
  if (cell) rows.push(["group", cell.group || "–"]);
  for (const [k, v] of rows) box.append(el("dt", { text: k }), el("dd", { text: v }));
  $("plate").querySelectorAll(".well.cursor").forEach((w) => w.classList.remove("cursor"));
  const node = $("plate").querySelector(`.well[data-well="${name}"]`);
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
        const node = $("plate").querySelector(`.well[data-well="${w}"]`);
        if (!node) continue;
        const r = node.getBoundingClientRect();
        const ring = el("div", { class: "grp" });
        Object.assign(ring.style, { left: `${r.left - origin.left - 2}px`, top: `${r.top - origin.top - 2}px`, width: `${r.width + 4}px`, height: `${r.height + 4}px` });
        layer.append(ring);
      }
      continue;
    }
    const rects = group.map((w) => $("plate").querySelector(`.well[data-well="${w}"]`)).filter(Boolean).map((n) => n.getBoundingClientRect());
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
  $("plate").querySelectorAll(".well").forEach((w) => w.classList.toggle("selecting", chosen.has(w.dataset.well)));
}

function wellAt(node) {
  const well = node && node.closest ? node.closest("#plate .well") : null;
  return well ? [Number(well.dataset.r), Number(well.dataset.c)] : null;
}

// Pointer events: one code path for mouse, pen and touch. A touch pointer stays captured
// by the well it started on, so the well under the finger is looked up by position.
// A drag assigns the toolbar's role, or only selects (Shift, or "Drag selects").
function setupPlatePointer() {
  const plate = $("plate");
  plate.addEventListener("pointerdown", (event) => {
    const at = wellAt(event.target);
    if (!at || (event.pointerType === "mouse" && event.button !== 0)) return;
    event.preventDefault();
    // Shift+click extends from the well the cursor is on, as in a spreadsheet.
    const anchor = event.shiftKey ? state.cursor.slice() : at;
    state.drag = { anchor, current: at, select: event.shiftKey || state.dragMode === "select" };
    markSelection();
  });
  document.addEventListener("pointermove", (event) => {
    if (!state.drag) return;
    const at = wellAt(document.elementFromPoint(event.clientX, event.clientY));
    if (at && (at[0] !== state.drag.current[0] || at[1] !== state.drag.current[1])) {
      state.drag.current = at;
      markSelection();
    }
  });
  document.addEventListener("pointerup", () => {
    if (!state.drag) return;
    const wells = dragWells();
    const selectOnly = state.drag.select;
    state.cursor = state.drag.current.slice();
    state.drag = null;
    markSelection();
    if (selectOnly) { select(wells); renderInspector(); return; }
    guard(() => assignWells(wells))();
  });
  document.addEventListener("pointercancel", () => { state.drag = null; markSelection(); });
  plate.addEventListener("keydown", plateKey);
}
