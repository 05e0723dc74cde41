/* plateflow web app: 4. Runs: the history, opening a run's review, editing a run again.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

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
  pinReview();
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
