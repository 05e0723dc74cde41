/* plateflow web app: 3. Review, the run's plate: its layout drawn small, the wells of the
 * selected finding highlighted, and an inspector listing what one well receives over the
 * run (from the simulator's ledger, GET /api/runs/ID/wells/WELL).
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

const runPlate = { view: null, run: "", cursor: [0, 0], highlight: [], asked: 0 };

// Draw the plate of the run under review (its own layout, not the editor's).
async function renderRunPlate(run) {
  const layout = (run.source || {}).layout;
  const box = $("run-plate");
  runPlate.run = run.run_id;
  runPlate.highlight = [];
  clear(box);
  clear($("run-well"));
  if (!layout) { box.append(el("p", { class: "muted", text: "no layout recorded" })); return; }
  const view = await api("POST", "/api/layout/view", { layout });
  if (runPlate.run !== run.run_id) return;  // another run was opened meanwhile
  runPlate.view = view;
  runPlate.cursor = [0, 0];
  box.dataset.size = view.size;
  box.style.setProperty("--cols", view.columns);
  for (let c = 0; c <= view.columns; c++) box.append(el("span", { class: "mhdr", text: c ? c : "" }));
  view.rows.forEach((r, ri) => {
    box.append(el("span", { class: "mhdr", text: r }));
    for (let c = 1; c <= view.columns; c++) {
      const cell = view.cells[r + c];
      box.append(el("span", { class: "mwell" + (cell ? " " + cell.role : "") + (cell && cell.group ? " grouped" : ""),
        title: `${r + c}: ${cell ? cell.liquid + (cell.group ? `, group ${cell.group}` : "") : "empty"}`,
        attrs: { "data-well": r + c, "data-r": ri, "data-c": c - 1 } }));
    }
  });
  markRunPlate();
}

function markRunPlate() {
  const view = runPlate.view;
  if (!view) return;
  const here = view.rows[runPlate.cursor[0]] + (runPlate.cursor[1] + 1);
  const lit = new Set(runPlate.highlight);
  $("run-plate").querySelectorAll(".mwell").forEach((w) => {
    w.classList.toggle("hl", lit.has(w.dataset.well));
    w.classList.toggle("cursor", w.dataset.well === here);
  });
}

// A finding's wells on the plate: the finding is marked, its wells ringed, the plate in view.
function showFindingWells(item, wells) {
  document.querySelectorAll("#review-findings li.selected").forEach((li) => {
    li.classList.remove("selected");
    const b = li.querySelector("button.show-wells");
    if (b) b.setAttribute("aria-pressed", "false");
  });
  item.classList.add("selected");
  item.querySelector("button.show-wells").setAttribute("aria-pressed", "true");
  runPlate.highlight = wells;
  const view = runPlate.view;
  if (view && wells.length) {
    const first = wells[0].match(/^([A-Z]+)(\d+)$/);
    if (first) runPlate.cursor = [Math.max(0, view.rows.indexOf(first[1])), Number(first[2]) - 1];
  }
  markRunPlate();
  $("run-plate-status").textContent = `${wells.length} well${wells.length > 1 ? "s" : ""} of the finding ringed on the plate: ${wellList(wells)}`;
  $("run-plate-card").scrollIntoView({ block: "nearest" });
  if (wells.length) guard(() => inspectRunWell(wells[0]))();
}

async function inspectRunWell(well) {
  const asked = ++runPlate.asked;  // a slower answer for an earlier well is dropped
  const data = await api("GET", `/api/runs/${encodeURIComponent(runPlate.run)}/wells/${encodeURIComponent(well)}`);
  if (asked !== runPlate.asked) return;
  const box = clear($("run-well"));
  const facts = [["role", data.role], ["liquid", data.liquid || "–"], ["group", data.group || "–"],
    ["concentration", data.concentration_text ?? data.concentration ?? "–"],
    ["dilution", data.dilution ? `1:${data.dilution}` : "–"], ["replicate", data.replicate ?? "–"],
    ["at the end", data.simulated ? `${volume(data.final_volume_ul)}` + (Object.keys(data.contents).length ? ` (${Object.entries(data.contents).map(([l, v]) => `${l} ${volume(v)}`).join(", ")})` : "") : "not simulated"]];
  box.append(el("h3", { text: `Well ${data.well}` }),
    el("dl", { class: "inspector" }, facts.flatMap(([k, v]) => [el("dt", { text: k }), el("dd", { text: v })])));
  if (!data.movements.length) {
    box.append(el("p", { class: "muted", text: data.simulated ? "receives nothing in this run" : "the run was not simulated" }));
    return;
  }
  box.append(el("table", { class: "table well-moves" },
    el("caption", { text: `What ${data.well} receives and loses over the run` }),
    el("thead", {}, el("tr", {}, el("th", { text: "Step" }), el("th", {}, el("span", { class: "visually-hidden", text: "added or removed" })), el("th", { text: "Liquid" }), el("th", { text: "Volume" }))),
    el("tbody", {}, data.movements.map((m) => el("tr", { class: m.kind + (m.by_hand ? " by-hand" : ""), attrs: { "data-step": m.step ?? "" } },
      el("td", { text: m.step ? `#${m.step} ${m.op}` : "before the run" }),
      el("td", { text: m.kind === "add" ? (m.by_hand ? "+ by hand" : "+") : "−", title: m.kind === "add" ? "added" : "removed" }),
      el("td", { text: m.liquid }),
      el("td", { class: "num", text: m.times > 1 ? `${m.times} × ${volume(m.volume_ul / m.times)}` : volume(m.volume_ul) }))))));
}

function runPlateKey(event) {
  const view = runPlate.view;
  const moves = { ArrowUp: [-1, 0], ArrowDown: [1, 0], ArrowLeft: [0, -1], ArrowRight: [0, 1] };
  if (!view || !moves[event.key]) return;
  event.preventDefault();
  const [dr, dc] = moves[event.key];
  runPlate.cursor = [Math.max(0, Math.min(view.rows.length - 1, runPlate.cursor[0] + dr)),
    Math.max(0, Math.min(view.columns - 1, runPlate.cursor[1] + dc))];
  markRunPlate();
  guard(() => inspectRunWell(view.rows[runPlate.cursor[0]] + (runPlate.cursor[1] + 1)))();
}

function setupRunPlate() {
  const box = $("run-plate");
  box.addEventListener("click", (event) => {
    const well = event.target.closest ? event.target.closest(".mwell") : null;
    if (!well) return;
    runPlate.cursor = [Number(well.dataset.r), Number(well.dataset.c)];
    markRunPlate();
    guard(() => inspectRunWell(well.dataset.well))();
  });
  box.addEventListener("keydown", runPlateKey);
}
