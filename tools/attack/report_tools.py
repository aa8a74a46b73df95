#!/usr/bin/python3
import json, sys, collections
sys.path.insert(0, "/tmp/attack")
from run_tools import verdict; from cases_tools import CASES
by = {(c["group"], c["name"]): c for c in CASES}; seen = set()
tot = collections.Counter(); bad = collections.Counter(); rows = []
for l in open("/tmp/attack/results_tools.jsonl"):
    r = json.loads(l); k = (r["group"], r["name"])
    if k not in by or k in seen: continue
    seen.add(k); v, why = verdict(by[k], r); tot[k[0]] += 1
    if v != "OK":
        bad[k[0]] += 1; rows.append("%s | %s | rc=%s | %s | %s" % (k[0], k[1], r["rc"], why[:200], r["stderr"].strip().replace("\n", " \\n ")[:300]))
for g in tot: print("%-16s cases %4d  OK %4d  DEFECT %3d" % (g, tot[g], tot[g] - bad[g], bad[g]))
print("total %d, defects %d, not yet run %d" % (sum(tot.values()), sum(bad.values()), len([k for k in by if k not in seen])))
if "-v" in sys.argv: print("\n".join(rows))
