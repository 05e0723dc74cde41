/* plateflow web app: 1. The protocol composer: options, text, drafts kept over a reload, a run's
 * inputs loaded back for editing.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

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
