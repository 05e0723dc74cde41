/* plateflow web app: 3. Review, the verdict part: commands, verdict, assumptions, by-hand banner,
 * findings with their acknowledgements, values the text leaves out.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

/* ---------- 3. review ---------- */

function sourceNode(step) {
  if (!step.source) return el("div", { class: "nosource", text: "no source sentence recorded" });
  const s = step.source;
  return el("div", { class: "source" }, s.before, el("mark", { text: s.match }), s.after);
}

function paramsNode(params) {
  const dl = el("dl", { class: "params" });
  for (const [key, value] of Object.entries(params || {})) dl.append(el("dt", { text: key }), el("dd", { text: value }));
  return dl;
}

function commandBlock(step, rejection) {
  if (!step.commands.length) {
    return el("div", { class: "nosource", text: state.run && state.run.compiled === false ? "not compiled: the compiler refused the protocol (see the verdict)" : "no robot commands (manual or merged step)" });
  }
  return el("ol", { class: "cmds", attrs: { "data-step": step.index, tabindex: "0", "aria-label": `robot commands of step ${typeof step.index === "number" ? step.index + 1 : step.index}` } }, step.commands.map((c) =>
    el("li", { class: rejection && rejection.index === c.index ? "bad" : "", title: `command ${c.index + 1}` },
      el("span", { class: "rule", text: c.rule || "—" }), c.label)));
}

function rejectionText(r) {
  const named = r.step !== null && r.step !== undefined && !String(r.reason).startsWith("step");
  const step = named ? ` (step ${r.step + 1})` : "";
  if (r.index === null || r.index === undefined) return `the compiler refuses${step}: ${r.reason}`;
  return `command ${r.index + 1} ${r.op}${step}: ${r.reason}`;
}

function renderVerdict(run) {
  const box = clear($("verdict"));
  const v = run.verdict;
  if (!v) { box.append(el("span", { class: "big bad", text: "NOT SIMULATED" })); return; }
  const o = outcomeOf(run);
  const text = o.key !== "refused" ? `${o.mark} ${o.label}` : v.ok ? "✖ REFUSED" : "✖ REJECTED";
  box.append(el("span", { class: `big ${o.cls}`, attrs: { "data-verdict": run.passed ? "passed" : "failed", "data-outcome": o.key }, text }));
  if ((run.verification || {}).family) box.append(el("span", { class: "family", text: `assay family: ${run.verification.family}` }));
  if (v.rejection) {
    box.append(el("span", { class: "reason", text: rejectionText(v.rejection) }));
  } else if (!run.passed) {
    box.append(el("span", { class: "reason", text: `validator did not pass it after ${run.attempts.length} attempt(s)` }));
  }
}

// What the compiler chose where the text is silent or the robot cannot do it as written
// (platform defaults and limits, the default layout, samples by hand): shown beside the
// verdict so the reviewer checks them before approving.
function renderAssumptions(run) {
  const box = clear($("assumptions"));
  // A dispense a person does is not an assumption: it is the banner and a manual step.
  const items = (run.assumptions || []).filter((a) => a.source !== "samples by hand");
  box.hidden = !items.length;
  if (!items.length) return;
  box.append(el("div", { class: "title", text: `Assumptions (${items.length}): values the protocol does not state exactly` }),
    el("ul", {}, items.map((a) => el("li", { attrs: { "data-step": a.step } },
      el("span", { class: "source", text: a.source }), a.message))));
}

function renderByHand(run) {
  const box = clear($("by-hand"));
  const hand = run.by_hand || { steps: [], liquids: [] };
  box.hidden = !hand.steps.length;
  if (!hand.steps.length) return;
  const wells = hand.liquids.reduce((n, l) => n + l.wells, 0);
  box.append(el("strong", { text: `You pipette in this run: ${hand.liquids.length} liquids into ${wells} wells by hand. ` }),
    el("ul", {}, hand.steps.map((h) => el("li", { text: h.message }))),
    el("span", { text: "They are listed under “Manual steps (yours)” and in the bill of materials." }));
}

function sourceLine(run, line) {
  const lines = ((run.source || {}).text || "").split("\n");
  return line && line <= lines.length ? lines[line - 1] : "";
}

// The character range of 1-based line `line` in `text` (its text only, not the newline).
function lineRange(text, line) {
  const lines = text.split("\n");
  if (!line || line > lines.length) return null;
  const start = lines.slice(0, line - 1).reduce((n, l) => n + l.length + 1, 0);
  return { start, end: start + lines[line - 1].length };
}

// How far down a textarea the character `offset` is, measured in a hidden copy of it at the
// same width (wrapped lines make line number x line height wrong).
function textareaOffset(area, offset) {
  const copy = area.cloneNode(false);
  for (const name of ["id", "name", "aria-label", "aria-describedby"]) copy.removeAttribute(name);
  copy.setAttribute("aria-hidden", "true");
  copy.tabIndex = -1;
  Object.assign(copy.style, { position: "absolute", visibility: "hidden", height: "0", minHeight: "0", width: `${area.clientWidth}px`, left: "-9999px" });
  copy.value = area.value.slice(0, offset);
  area.parentNode.append(copy);  // beside it, so the same rules style it
  const top = copy.scrollHeight;
  copy.remove();
  return top;
}

// "show line N in the protocol": the Protocol view with exactly that line of the run's text
// selected and scrolled into view. The finding's line numbers are of the run's text: when
// the editor holds other text, the run's inputs are loaded first (the Edit path, which says
// so in the editing banner), so the selection is never of a different sentence.
async function showSourceLine(run, line) {
  const area = $("protocol-text");
  const text = (run.source || {}).text || "";
  if (area.value !== text.replace(/\r\n?/g, "\n")) await editRun(run.run_id);
  const range = lineRange(area.value, line);
  if (!range) throw new ApiError("InputError", `line ${line} is not in the protocol text of run ${run.run_id}`);
  navigate("#/protocol");
  showView("protocol");  // now, not on the hashchange, so the textarea can take the focus
  area.focus({ preventScroll: true });
  area.setSelectionRange(range.start, range.end, "forward");
  // Chromium scrolls to the caret (the line's end) by itself; this puts the line's start a
  // third of the way down in every browser, with the lines before it for context.
  area.scrollTop = Math.max(0, textareaOffset(area, range.start) - area.clientHeight / 3);
  area.scrollIntoView({ block: "nearest" });
}

// Every finding of the final attempt: check id, step, line (quoted), wells and the fix.
function renderFindings(run) {
  const box = clear($("review-findings"));
  const last = (run.attempts || [])[run.attempts.length - 1];
  const findings = last ? last.findings : [];
  const toAck = (run.verification || {}).to_acknowledge || [];
  const acked = new Set((run.verification || {}).acknowledged || []);
  box.hidden = !findings.length && !toAck.length;
  if (box.hidden) return;
  box.append(el("h2", { text: `Findings (${findings.length})` }));
  box.append(el("ul", { class: "findings" }, findings.map((f) => {
    const quote = sourceLine(run, f.line);
    return el("li", { class: f.severity === "error" ? "error" : "", attrs: { "data-check": f.check || f.criterion } },
      el("span", { class: "where", text: [f.severity, f.check || f.criterion, f.step_number ? `step ${f.step_number}` : "", f.line ? `line ${f.line}` : "", (f.wells || []).length ? `wells ${f.wells.join(" ")}` : ""].filter(Boolean).join(" · ") }),
      f.message, f.fix ? el("span", { class: "fix", text: ` Fix: ${f.fix}` }) : null,
      quote ? el("div", { class: "quote" }, el("span", { class: "muted", text: `line ${f.line}: ` }), el("mark", { text: quote })) : null,
      quote ? el("button", { class: "link show-line", text: `show line ${f.line} in the protocol`,
        attrs: { type: "button", "data-line": String(f.line) },
        on: { click: guard(() => showSourceLine(run, f.line)) } }) : null,
      (f.wells || []).length ? el("button", { class: "link show-wells", text: `show ${f.wells.length === 1 ? "the well" : `the ${f.wells.length} wells`} on the plate`,
        attrs: { type: "button", "aria-pressed": "false" },
        on: { click: (event) => showFindingWells(event.target.closest("li"), f.wells) } }) : null);
  })));
  if (toAck.length) {
    box.append(el("fieldset", { class: "ack" }, el("legend", { text: "Acknowledge each warning to approve" }),
      toAck.map((w, i) => el("label", { class: "ack-item" },
        el("input", { attrs: { type: "checkbox", "data-warning": String(i), ...(acked.has(w) ? { checked: "", disabled: "" } : {}) }, on: { change: updateApprove } }), w))));
  }
}

function acknowledged() {
  const toAck = ((state.run || {}).verification || {}).to_acknowledge || [];
  return [...document.querySelectorAll("#review-findings input[data-warning]")].filter((c) => c.checked).map((c) => toAck[Number(c.dataset.warning)]);
}

function updateApprove() {
  const run = state.run;
  if (!run) return;
  const o = outcomeOf(run);
  const toAck = (run.verification || {}).to_acknowledge || [];
  const ready = o.key === "verified" || (o.key === "needs_review" && acknowledged().length === toAck.length);
  const approve = $("approve");
  approve.disabled = !!run.approval || o.key === "refused" || !ready || !run.digest;
  approve.title = o.key === "refused" ? "a REFUSED run cannot be approved" : ready ? "" : "acknowledge each warning first";
}

function renderValuesForm(run) {
  const step = clear($("value-step"));
  for (const s of run.steps || []) step.append(el("option", { attrs: { value: String(s.index + 1) }, text: `#${s.index + 1} ${s.op}: ${s.summary}` }));
  $("values-box").hidden = !(run.steps || []).length;
  renderValueList();
}

function renderValueList() {
  const list = clear($("value-list"));
  for (const [i, v] of state.values.entries()) {
    list.append(el("li", {}, v, el("button", { class: "link", text: "remove", attrs: { type: "button", "aria-label": `remove ${v}` }, on: { click: () => { state.values.splice(i, 1); renderValueList(); } } })));
  }
  $("values-rerun").disabled = !state.values.length;
}

function addValue() {
  const value = $("value-text").value.trim();
  if (!value) throw new ApiError("InputError", "type the value with its unit, e.g. 100 uL, 30 min, 37 C");
  state.values.push(`${$("value-step").value}.${$("value-param").value}=${value}`);
  $("value-text").value = "";
  renderValueList();
}

async function rerunWithValues() {
  const values = state.values.slice();
  await editRun(state.run.run_id);
  state.values = values;
  renderEditing();
  navigate("#/protocol");
  await translate();
}
