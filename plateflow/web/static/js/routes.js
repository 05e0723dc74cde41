/* plateflow web app: Views and the URL: #/protocol, #/layout, #/review/ID, #/runs, #/runs/ID.
 * start() wires the page; it runs once the deferred scripts have all loaded.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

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
    pinReview();  // the user chose this review while a job is on its way
    if (!state.run || state.run.run_id !== id) await openRun(id, { route: false });
    showView("review");
  } else if (view === "runs" && id) {
    await editRun(id);
    showView("protocol");
  } else {
    showView(["protocol", "layout", "review", "runs"].includes(view) ? view : "protocol");
  }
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
  setupPlatePointer();
  setupGroups();
  setupRunPlate();
  setupTemplates();
  setupTimeline();
  setRole("calibrant");
  guard(async () => {
    await loadOptions();
    if (!(await restoreDraft())) setLayout(await api("POST", "/api/layout/empty", { size: 96 }));
    await route();
    await reattach();
    await Promise.all([loadExamples(), loadTemplates()]);
    document.body.dataset.ready = "true";
  })();
}

document.addEventListener("DOMContentLoaded", start);
