/* plateflow web app: 3. Review, the step timeline: a slider under the run's plate that
 * fills each well to what it holds after the chosen instrument step (from the simulator's
 * ledger, GET /api/runs/ID/timeline), so the plate can be read step by step.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

const timeline = { data: null, run: "", most: 0 };

async function loadTimeline(run) {
  const box = $("timeline");
  timeline.run = run.run_id;
  timeline.data = null;
  box.hidden = true;
  $("run-plate").classList.remove("timeline-on");
  const data = await api("GET", `/api/runs/${encodeURIComponent(run.run_id)}/timeline`);
  if (timeline.run !== run.run_id || !data.simulated || data.points.length < 2) return;
  if (!$("run-plate").querySelector(".mwell")) return;  // no layout drawn: nothing to fill
  timeline.data = data;
  timeline.most = Math.max(1, ...Object.values(data.wells).flat());
  const slider = $("timeline-step");
  slider.max = String(data.points.length - 1);
  slider.value = slider.max;
  box.hidden = false;
  // The roles stay drawn until the slider is moved: at the end of most runs every used
  // well is full, and the fill would hide which well is which.
  $("timeline-label").textContent = `${data.points.length - 1} steps: move the slider (or use the arrow keys) to fill each well with what it holds after a step`;
}

function drawTimeline() {
  const data = timeline.data;
  if (!data) return;
  const p = Number($("timeline-step").value);
  const plate = $("run-plate");
  plate.classList.add("timeline-on");
  let filled = 0, top = 0;
  plate.querySelectorAll(".mwell").forEach((w) => {
    const ul = (data.wells[w.dataset.well] || [])[p] || 0;
    if (ul > 0) filled += 1;
    top = Math.max(top, ul);
    w.style.setProperty("--fill", String(Math.min(1, ul / timeline.most)));
    w.dataset.ul = String(ul);
  });
  const point = data.points[p];
  $("timeline-step").setAttribute("aria-valuetext", point.label);
  $("timeline-label").textContent = `${point.label}: ${filled} well${filled === 1 ? "" : "s"} hold liquid` +
    (filled ? `, up to ${volume(top)}` : "");
}

function setupTimeline() {
  $("timeline-step").addEventListener("input", drawTimeline);
}
