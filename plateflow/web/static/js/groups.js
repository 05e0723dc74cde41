/* plateflow web app: 2. Named well groups (NSB, B0, QC1 ... any name) and what a drag does.
 *
 * A group is a name on wells that already hold something; the server keeps it in the
 * layout (the `group` field, a `group` column in the CSV), and a protocol step can aim
 * at it by name. Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

function wellList(wells) {
  return wells.length > 8 ? `${wells.slice(0, 8).join(" ")} …` : wells.join(" ");
}

function renderGroups(view) {
  const named = view.named_groups || {};
  const list = clear($("group-list"));
  const options = clear($("group-names"));
  for (const [name, wells] of Object.entries(named)) {
    options.append(el("option", { attrs: { value: name } }));
    list.append(el("li", { attrs: { "data-group": name } },
      el("button", { class: "link", text: name, attrs: { type: "button", "aria-label": `select group ${name} (${wells.length} wells)` },
        on: { click: () => { $("group-name").value = name; select(wells); } } }),
      el("span", { class: "muted", text: ` ${wells.length} well${wells.length > 1 ? "s" : ""}: ${wellList(wells)}` })));
  }
  if (!Object.keys(named).length) list.append(el("li", { class: "muted", text: "no named groups" }));
}

// Name the selected wells (an empty name is "Ungroup"): the server refuses wells that
// hold nothing and names a role's built-in group (standards, blanks ...) may not take.
async function nameGroup(ungroup) {
  const wells = state.selection.slice();
  if (!wells.length) throw new ApiError("InputError", "select the wells first: “Drag selects”, Shift+drag, Shift+arrow keys, or a group's name");
  const name = ungroup ? "" : $("group-name").value.trim();
  if (!name && !ungroup) throw new ApiError("InputError", "type the group's name first, e.g. NSB, B0 or QC1");
  const view = state.layouts[state.size];
  const next = await api("POST", "/api/layout/group", { layout: view.layout, wells, name });
  state.selection = [];
  const n = `${wells.length} well${wells.length > 1 ? "s" : ""}`;
  changeLayout(next, name ? `${n} named ${name} (Ctrl+Z undoes)` : `${n} taken out of their group (Ctrl+Z undoes)`);
}

function setDragMode(mode) {
  state.dragMode = mode;
  document.querySelectorAll("#drag-mode button").forEach((b) => {
    const on = b.dataset.mode === mode;
    b.classList.toggle("on", on);
    b.setAttribute("aria-pressed", on ? "true" : "false");
  });
}

function setupGroups() {
  $("name-group").addEventListener("click", guard(() => nameGroup(false)));
  $("ungroup").addEventListener("click", guard(() => nameGroup(true)));
  $("group-name").addEventListener("keydown", (event) => {
    if (event.key === "Enter") { event.preventDefault(); guard(() => nameGroup(false))(); }
  });
  document.querySelectorAll("#drag-mode button").forEach((b) => b.addEventListener("click", () => setDragMode(b.dataset.mode)));
  setDragMode("assign");
}
