/* The audit trail view: GET /api/audit with filters; every value is put as text. */
"use strict";

async function loadAudit() {
  const params = new URLSearchParams();
  for (const [key, id] of [["run", "audit-run"], ["kind", "audit-kind"], ["who", "audit-who"]]) {
    const value = document.getElementById(id).value.trim();
    if (value) params.set(key, value);
  }
  const run = document.getElementById("audit-run").value.trim();
  document.getElementById("audit-csv").href = "/api/audit.csv" + (run ? `?run=${encodeURIComponent(run)}` : "");
  const response = await fetch("/api/audit?" + params.toString());
  const data = await response.json();
  const chain = document.getElementById("audit-chain");
  if (!response.ok) { chain.textContent = (data.error && data.error.message) || "cannot read the trail"; return; }
  chain.textContent = data.chain_intact ? "hash chain intact" : `hash chain broken at event ${data.broken_at.join(", ")}`;
  chain.className = data.chain_intact ? "chain-ok" : "chain-bad";
  const kinds = document.getElementById("audit-kind");
  if (kinds.options.length === 1) {
    for (const kind of data.kinds) kinds.append(new Option(kind, kind));
  }
  const body = document.querySelector("#audit-table tbody");
  body.replaceChildren();
  for (const event of data.events.slice().reverse()) {
    const row = document.createElement("tr");
    for (const [key, cls] of [["seq"], ["at"], ["actor"], ["kind"], ["object"], ["detail", "detail"], ["client"]]) {
      const cell = document.createElement("td");
      cell.textContent = String(event[key] ?? "");
      if (cls) cell.className = cls;
      row.append(cell);
    }
    body.append(row);
  }
  document.body.dataset.ready = "true";
}

document.getElementById("audit-filter").addEventListener("submit", (event) => {
  event.preventDefault();
  loadAudit();
});
loadAudit();
