/* plateflow web app: A translation job: start it, follow it by long polling, reattach after a reload.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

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
  state.pinned = false;  // a new job: its result opens unless the user opens a review meanwhile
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
  // A review on screen at the reload was one the user chose while the job ran (a job's
  // result only opens at its end): it stays, as it would have without the reload.
  if (/^#\/review\/./.test(location.hash)) state.pinned = true;
  startFollowing(job.id);
}
