/* plateflow web app: 3. Review, the page: figures, steps, BOM, deck, downloads, approval.
 *
 * Plain scripts loaded in order (see index.html), sharing one global scope. */
"use strict";

function focusReview() {
  requestAnimationFrame(() => $("review-title").focus());
}

function renderReview(run) {
  state.run = run;
  $("review-empty").hidden = true;
  $("review").hidden = false;
  $("review-title").textContent = `Review of run ${run.run_id}` + (run.protocol_name ? ` · ${run.protocol_name}` : "");
  renderVerdict(run);
  renderByHand(run);
  renderAssumptions(run);
  renderFindings(run);
  guard(async () => { await renderRunPlate(run); await loadTimeline(run); })();
  renderValuesForm(run);
  renderUserValues(run);
  const figures = clear($("figures"));
  const fig = (label, value) => figures.append(el("div", {}, el("dt", { text: label }), el("dd", { text: value, title: String(value) })));
  fig("outcome", run.outcome);
  fig("kit", run.kit_title || run.protocol_name || "untitled");
  fig("est. run time", duration(run.estimated_time_s));
  fig("commands", run.command_count ?? "–");
  fig("tips", run.bom ? run.bom.tips : "–");
  fig("plan sha256", run.digest ? run.digest.slice(0, 12) : "–");
  updateApprove();
  const o = outcomeOf(run);
  const detail = (run.approvals || [])[run.approvals.length - 1];
  $("approval").textContent = run.approval
    ? `approved by ${run.approval.by} on ${new Date(run.approval.at).toLocaleString()}` + (detail ? ` (${detail.outcome.replace("_", " ")}, plan ${detail.digest.slice(0, 12)}${detail.acknowledged.length ? `, ${detail.acknowledged.length} warning(s) acknowledged` : ""})` : "")
    : o.key === "refused" ? "cannot be approved: the run is REFUSED" : "not approved yet";
  const downloads = clear($("downloads"));
  if ((run.downloads || []).length) {
    downloads.append(el("span", { class: "dl-title", text: run.releasable ?? run.passed ? "Download (verified):" : "Download draft (NOT verified, for review only):" }));
  }
  for (const d of run.downloads || []) {
    downloads.append(el("a", { class: d.verified ? "verified" : "unverified", text: d.label, attrs: { href: d.url, download: d.filename, "data-name": d.name },
      on: { click: (event) => { event.preventDefault(); guard(() => downloadFile(d.url, d.filename))(); } } }));
  }
  const steps = clear($("steps"));
  const rejection = run.verdict ? run.verdict.rejection : null;
  for (const step of run.steps || []) {
    const rejected = rejection && (rejection.index !== null
      ? step.commands.some((c) => c.index === rejection.index) : rejection.step === step.index);
    const warn = step.warnings && step.warnings.length ? el("ul", { class: "warnings" }, step.warnings.map((w) => el("li", { text: w }))) : null;
    steps.append(el("div", { class: "step" + (rejected ? " rejected" : ""), attrs: { "data-step": step.index } },
      el("div", {}, el("div", {}, el("span", { class: "num", text: `#${step.index + 1}` }), el("span", { class: "op", text: step.op }), step.summary), sourceNode(step),
        step.rules && step.rules.length ? el("div", { class: "rules", text: `trigger “${step.trigger}” → rules ${step.rules.map((r) => r.split(" ")[0]).join(", ")}` }) : null, warn),
      paramsNode(step.params),
      commandBlock(step, rejection)));
  }
  if (!(run.steps || []).length) steps.append(el("p", { class: "muted", text: "no instrument steps" }));
  if ((run.other_commands || []).length) {
    steps.append(el("div", { class: "step" },
      el("div", {}, el("span", { class: "op", text: "set-up" }), "commands of no single step"),
      el("div"), commandBlock({ index: "other", commands: run.other_commands }, rejection)));
  }
  renderBom(run.bom, run.by_hand);
  renderDeck(run.deck);
  const manual = clear($("manual"));
  for (const h of (run.by_hand || {}).steps || []) manual.append(el("li", { class: "by-hand", text: `By hand (step ${h.step + 1}): ${h.message}` }));
  for (const m of run.manual || []) manual.append(el("li", { text: m.text }));
  for (const r of run.reservoirs || []) manual.append(el("li", { text: `Load reservoir ${r.position}: ${r.reagent}${r.role === "wash" ? " (wash)" : ""}` }));
  if (!manual.children.length) manual.append(el("li", { class: "muted", text: "none" }));
}

function renderBom(bom, hand) {
  const box = clear($("bom"));
  if (!bom) { box.append(el("p", { class: "muted", text: "not simulated: the protocol was not compiled" })); return; }
  const liquids = (hand || {}).liquids || [];
  if (liquids.length) {
    box.append(el("div", { class: "table-wrap", attrs: { tabindex: "0", role: "region", "aria-label": "liquids you pipette by hand" } }, el("table", { class: "table bom by-hand" },
      el("caption", { text: "Pipetted by you (not in the reservoir)" }),
      el("thead", {}, el("tr", {}, el("th", { text: "Liquid" }), el("th", { text: "Wells" }), el("th", { text: "Volume" }))),
      el("tbody", {}, liquids.map((l) => el("tr", {}, el("td", { text: l.liquid }), el("td", { class: "num", text: l.wells }), el("td", { class: "num", text: volume(l.volume_ul) })))))));
  }
  const body = el("tbody", {}, bom.reservoirs.map((r) => el("tr", {},
    el("td", { class: "num", text: r.position }), el("td", { text: r.place || "" }), el("td", { text: r.liquid }), el("td", { class: "num", text: volume(r.volume_ul) }))));
  box.append(el("table", { class: "table bom" }, el("thead", {}, el("tr", {}, el("th", { text: "Pos." }), el("th", { text: "Where" }), el("th", { text: "Load" }), el("th", { text: "Volume" }))), body));
  box.append(el("p", { class: "muted", text: `Tips: ${bom.tips}. Volumes include each trough's, tube's or source well's dead volume.` }));
}

function renderDeck(deck) {
  const box = clear($("deck"));
  if (!deck) return;
  const wrap = el("div", { class: "deck" });
  for (const d of deck.decks) {
    const xs = d.slots.map((s) => s.x), ys = d.slots.map((s) => s.y);
    // Slots keep their relative positions; columns and rows are squeezed to fit the side panel.
    const colsX = [...new Set(xs)].sort((a, b) => a - b), rowsY = [...new Set(ys)].sort((a, b) => a - b);
    const w = 112, h = 34, gap = 6;
    const area = el("div", { class: "deck-box" });
    area.style.width = `${colsX.length * (w + gap) + gap}px`;
    area.style.height = `${rowsY.length * (h + gap) + gap}px`;
    for (const s of d.slots) {
      const slot = el("div", { class: "slot" + (s.home ? " home" : ""), title: `${d.label} slot ${s.number}: ${s.fixture}` },
        el("span", { class: "n", text: s.number }), s.fixture);
      Object.assign(slot.style, { left: `${gap + colsX.indexOf(s.x) * (w + gap)}px`, top: `${gap + rowsY.indexOf(s.y) * (h + gap)}px`, width: `${w}px`, height: `${h}px` });
      area.append(slot);
    }
    wrap.append(el("div", {}, el("div", { class: "deck-title", text: d.label }), area));
  }
  const sources = (block, title) => {
    const grid = el("div", { class: "reservoir-grid" });
    grid.style.gridTemplateColumns = `repeat(${block.columns}, 1fr)`;
    for (const p of block.positions) {
      grid.append(el("div", { class: p.liquid ? "used" : "", title: `${p.position} (${p.place}): ${p.liquid || "empty"}` },
        el("b", { text: p.position }), p.liquid || (p.wash ? "(wash)" : "")));
    }
    wrap.append(el("div", {}, el("div", { class: "deck-title", text: title }), grid));
  };
  sources(deck.reservoir, `Reagent reservoir (slot ${deck.reservoir.slot ?? 5})`);
  if (deck.samples) sources(deck.samples, `${deck.samples.label[0].toUpperCase()}${deck.samples.label.slice(1)} (slot ${deck.samples.slot}): standards and samples`);
  box.append(wrap);
}

async function approveRun() {
  const run = state.run;
  const by = $("approver").value.trim();
  if (!by) throw new ApiError("InputError", "type your name in “Approved by” first: the run store records who approved");
  // The request names what the page shows: the server refuses it for another run or plan.
  const updated = await api("POST", `/api/runs/${encodeURIComponent(run.run_id)}/approve`,
    { by, run_id: run.run_id, digest: run.digest, acknowledged: acknowledged() });
  renderReview(updated);
}

// Values the reviewer typed in (translate --set): recorded with the run as theirs, and
// shown apart from what the text says so that nobody takes them for the kit's.
function renderUserValues(run) {
  const given = run.user_values || [];
  const box = clear($("user-values"));
  box.hidden = !given.length;
  if (!given.length) return;
  box.append(el("strong", { text: "Values you set (not in the text): " }), given.join("; "));
}
