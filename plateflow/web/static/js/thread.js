/* plateflow web app: The translation thread: the user's turn, each attempt, the result.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

function addTurn(node) {
  $("thread-empty").hidden = true;
  $("thread").append(node);
  node.scrollIntoView({ block: "end" });
}

function userTurn(text, parser, validator) {
  const preview = text.length > 1200 ? text.slice(0, 1200) + "\n…" : text;
  return el("div", { class: "turn user" },
    el("div", { class: "turn-head" }, "You", el("span", { class: "muted", text: `parser ${parser} · validator ${validator} · layout: ${layoutSummary()}` })),
    el("pre", { class: "protocol-echo", text: preview, attrs: { tabindex: "0" } }));
}

function findingList(findings) {
  if (!findings || !findings.length) return null;
  return el("ul", { class: "findings" }, findings.map((f) =>
    el("li", { class: f.severity === "error" ? "error" : "" },
      el("span", { class: "where", text: `${f.severity === "warning" ? "warning · " : ""}${f.source} · ${f.criterion} · ${f.location}` }),
      f.message, f.fix ? el("span", { class: "fix", text: ` Fix: ${f.fix}` }) : null)));
}

function attemptTurn(event) {
  const badge = event.passed
    ? el("span", { class: "badge ok", text: "passed" })
    : el("span", { class: "badge bad", text: event.error ? "error" : "failed" });
  const turn = el("div", { class: "turn attempt", attrs: { "data-attempt": event.number } },
    el("div", { class: "turn-head" }, `Attempt ${event.number}`, badge,
      el("span", { class: "muted", text: event.parser ? `parser ${event.parser}` : "" })));
  if (event.feedback) {
    turn.append(el("details", { class: "feedback" }, el("summary", { text: "validator feedback given to this attempt" }), el("pre", { text: event.feedback, attrs: { tabindex: "0" } })));
  }
  if (event.kit_title) turn.append(el("div", { class: "section-title", text: "KIT_TITLE" }), el("div", { text: event.kit_title }));
  if (event.manual) {
    const loads = (event.reservoirs || []).map((r) => el("li", { class: "load", text: `Load reservoir ${r.position}: ${r.reagent}${r.role === "wash" ? " (wash)" : ""}` }));
    turn.append(el("div", { class: "section-title", text: `MANUAL (${event.manual.length} steps, ${loads.length} reservoirs to load)` }),
      el("ol", { class: "manual-steps" }, event.manual.map((m) => el("li", { text: m.text })), loads));
  }
  if (event.instrument) {
    turn.append(el("div", { class: "section-title", text: `INSTRUMENT (${event.instrument.length})` }),
      el("ol", { class: "instrument-steps" }, event.instrument.map((s) =>
        el("li", {}, el("span", { class: "op", text: s.op }), s.summary))));
  }
  if (event.tagged) {
    turn.append(el("details", { class: "tagged" }, el("summary", { text: "tagged text (<KIT_TITLE> / <MANUAL> / <INSTRUMENT>)" }), el("pre", { text: event.tagged, attrs: { tabindex: "0" } })));
  }
  if (event.simulation) {
    const sim = event.simulation;
    turn.append(el("div", { class: "section-title", text: "DIGITAL TWIN" }),
      el("div", { class: sim.ok ? "" : "verdict-bad" },
        sim.ok ? `${sim.commands} commands simulated without a fault` : `rejected: ${rejectionText(sim.rejection)}`));
  }
  if (event.findings && event.findings.length) {
    turn.append(el("div", { class: "section-title", text: `FINDINGS (${event.findings.length})` }), findingList(event.findings));
  } else if (event.validators && event.validators.length) {
    turn.append(el("div", { class: "section-title", text: "VALIDATOR" }),
      el("div", { text: `no findings (${event.validators.join(" + ")}: completeness, parameters, order, physics)` }));
  }
  if (event.error && !(event.findings || []).length) turn.append(el("ul", { class: "findings" }, el("li", { class: "error" }, el("span", { class: "where", text: event.error.kind }), event.error.message)));
  return turn;
}

const OUTCOME = {
  verified: { cls: "ok", mark: "✔", text: "verified: review and approve before running" },
  needs_review: { cls: "warn", mark: "⚠", text: "needs review: acknowledge each warning to approve" },
  refused: { cls: "bad", mark: "✖", text: "refused: nothing can be approved; fix what it lists" },
};
function outcomeOf(run) {
  const v = run.verification || {};
  const key = v.outcome || (run.passed ? "verified" : "refused");
  return { key, label: v.label || key.replace("_", " ").toUpperCase(), ...(OUTCOME[key] || OUTCOME.refused) };
}

function finalTurn(run) {
  const o = outcomeOf(run);
  return el("div", { class: "turn final", attrs: { "data-run": run.run_id } },
    el("div", { class: "turn-head" }, "Result",
      el("span", { class: `badge ${o.cls}`, text: run.outcome }),
      el("span", { class: `badge ${o.cls}`, attrs: { "data-outcome": o.key }, text: o.label }),
      el("span", { class: "muted", text: `run ${run.run_id}: ${o.text}` })),
    run.error ? el("div", { class: "run-error", text: run.error }) : null,
    (run.notes || []).length ? el("ul", { class: "notes" }, run.notes.map((n) => el("li", { text: n }))) : null,
    el("button", { class: "primary", text: "Open review", attrs: { "aria-label": `Open review of run ${run.run_id}` },
      on: { click: guard(() => openRun(run.run_id)) } }));
}
