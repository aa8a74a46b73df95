#!/usr/bin/python3
"""Re-judges results_py.jsonl with the current verdict rules and case list; prints totals and defects."""
import json, sys, collections
sys.path.insert(0, "/tmp/attack")
from run_py import verdict; from cases_py import CASES
byname = {(c["group"], c["name"]): c for c in CASES}
tot = collections.Counter(); bad = collections.Counter(); rows = []
seen = set()
for l in open("/tmp/attack/results_py.jsonl"):
    r = json.loads(l); k = (r["group"], r["name"])
    if k not in byname or k in seen: continue
    seen.add(k)
    v, why = verdict(byname[k], r["rc"], r["result"], r["stderr"])
    tot[r["group"]] += 1
    if v != "OK":
        bad[r["group"]] += 1; res = r["result"] or {}
        rows.append("%s | %s | %s | %s" % (r["group"], r["name"], why[:160], (res.get("msg") or res.get("desc") or "")[:200].replace("\n", "\\n")))
missing = [k for k in byname if k not in seen]
for g in tot: print("%-18s cases %4d  OK %4d  DEFECT %3d" % (g, tot[g], tot[g] - bad[g], bad[g]))
print("total cases %d, defects %d, not yet run %d" % (sum(tot.values()), sum(bad.values()), len(missing)))
if "-v" in sys.argv: print("\n".join(rows))
