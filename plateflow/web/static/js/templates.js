/* plateflow web app: Where a run starts from: the protocol and layout saved as files, named
 * templates kept in the run store (list, open, replace, delete), and the bundled examples
 * one click away on the empty page.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

state.templates = [];      // summaries from GET /api/templates
state.confirming = null;   // {action, id}: a delete or replace waits for its second click

function fileStem(name, fallback) {
  const stem = String(name || "").replace(/\.[a-z0-9]+$/i, "").replace(/[^A-Za-z0-9_-]+/g, "_").replace(/^_+|_+$/g, "");
  return stem || fallback;
}

function downloadProtocol() {
  const text = $("protocol-text").value;
  if (!text.trim()) throw new ApiError("InputError", "the protocol text is empty: type or load one before saving it");
  const name = fileStem($("template-name").value || state.protocolName, "protocol");
  saveBlob(new Blob([text], { type: "text/plain;charset=utf-8" }), `${name}.txt`);
  setTemplateStatus(`saved the protocol text as ${name}.txt`);
}

function setTemplateStatus(text) { $("template-status").textContent = text; }

function currentOptions() {
  return { parser: $("parser").value, validator: $("validator").value, attempts: $("attempts").value };
}

async function loadTemplates() {
  state.templates = (await api("GET", "/api/templates")).templates;
  renderTemplates();
}

function renderTemplates() {
  const list = clear($("template-list"));
  $("templates-empty").hidden = state.templates.length > 0;
  for (const t of state.templates) {
    const confirming = state.confirming && state.confirming.action === "delete" && state.confirming.id === t.id;
    list.append(el("li", { class: "template" },
      el("span", { class: "template-name", text: t.name }),
      el("span", { class: "muted", text: ` ${t.updated_at.slice(0, 16).replace("T", " ")}` }),
      el("button", { class: "link", text: "Open", attrs: { type: "button", "aria-label": `Open template ${t.name}` },
        on: { click: guard(() => openTemplate(t.id)) } }),
      el("button", { class: confirming ? "link danger" : "link",
        text: confirming ? "Click again to delete" : "Delete",
        attrs: { type: "button", "aria-label": confirming ? `Click again to delete template ${t.name}` : `Delete template ${t.name}` },
        on: { click: guard(() => deleteTemplate(t)) } })));
  }
}

async function saveTemplate() {
  const name = $("template-name").value.trim().replace(/\s+/g, " ");
  if (!name) throw new ApiError("InputError", "a template needs a name: type one in 'Template name'");
  const existing = state.templates.find((t) => t.name === name);
  if (existing && !(state.confirming && state.confirming.action === "replace" && state.confirming.id === existing.id)) {
    state.confirming = { action: "replace", id: existing.id };
    $("save-template").textContent = "Replace template";
    setTemplateStatus(`a template “${name}” exists: click “Replace template” to overwrite it, or change the name`);
    return;
  }
  const saved = await api("POST", "/api/templates", {
    name, text: $("protocol-text").value, layout: currentLayout(), options: currentOptions() });
  resetConfirm();
  await loadTemplates();
  setTemplateStatus(`${existing ? "replaced" : "saved"} template “${saved.name}” (text, layout and options)`);
}

function resetConfirm() {
  state.confirming = null;
  $("save-template").textContent = "Save as template";
}

async function openTemplate(id) {
  const t = await api("GET", `/api/templates/${encodeURIComponent(id)}`);
  await loadStart({ ...t.options, text: t.text, name: "", layout: t.layout });
  $("template-name").value = t.name;
  resetConfirm();
  setTemplateStatus(`opened template “${t.name}”: edit it, or Translate`);
}

async function deleteTemplate(t) {
  if (!(state.confirming && state.confirming.action === "delete" && state.confirming.id === t.id)) {
    state.confirming = { action: "delete", id: t.id };
    renderTemplates();
    setTemplateStatus(`click again to delete template “${t.name}”`);
    return;
  }
  await api("DELETE", `/api/templates/${encodeURIComponent(t.id)}`);
  resetConfirm();
  await loadTemplates();
  setTemplateStatus(`deleted template “${t.name}”`);
}

// Text, options and layout into the editor; the plate before it stays one Ctrl+Z away.
async function loadStart(src) {
  const before = state.layouts[state.size];
  await loadInputs(src, "", []);
  if (before) { state.undo.push(before); state.redo = []; $("undo").disabled = false; }
  saveDraft();
}

async function loadExamples() {
  const list = clear($("example-list"));
  const { examples } = await api("GET", "/api/examples");
  $("examples").hidden = !examples.length;
  for (const ex of examples) {
    list.append(el("li", {}, el("button", { class: "example", text: ex.title,
      attrs: { type: "button", "data-example": ex.name, "aria-label": `Try the example: ${ex.title}` },
      on: { click: guard(() => openExample(ex.name)) } })));
  }
}

async function openExample(name) {
  const ex = await api("GET", `/api/examples/${encodeURIComponent(name)}`);
  await loadStart({ text: ex.text, name: `${name}.txt`, layout: ex.layout });
  setTemplateStatus(`example “${name}” loaded with its ${ex.layout.wells.length}-well layout: press Translate`);
  $("translate").focus();
}

function setupTemplates() {
  $("download-protocol").addEventListener("click", guard(downloadProtocol));
  $("download-layout").addEventListener("click", guard(exportLayout));
  $("save-template").addEventListener("click", guard(saveTemplate));
  $("template-name").addEventListener("input", resetConfirm);
}
