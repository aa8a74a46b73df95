#!/usr/bin/python3
"""Runs the Python attack cases of cases_py.py, each in its own subprocess (30 s timeout).
usage: run_py.py [--group G] [--range A:B] [--list]   -> appends to results_py.jsonl"""
import json, os, subprocess, sys, time, argparse
sys.path.insert(0, "/tmp/attack")
from cases_py import CASES
ENV = dict(os.environ, PYTHONPATH="/work/main/build/python", PYTHONWARNINGS="always")
WRAP = r'''
import json, sys, math, warnings
warnings.filterwarnings("ignore", category=RuntimeWarning)
with open("/tmp/attack/fixture.py") as _f: exec(_f.read())
import numpy as np
def finite_all(x, depth=0):
    if depth > 4: return True
    if isinstance(x, np.ndarray):
        return not (x.dtype.kind in "fc" and x.size and not np.isfinite(x).all())
    if isinstance(x, float): return math.isfinite(x)
    if isinstance(x, (tuple, list)): return all(finite_all(v, depth+1) for v in x)
    if isinstance(x, dict): return all(finite_all(v, depth+1) for v in x.values())
    for attr in ("translation_percent","rotation_deg_per_100m","ate_rmse_m","rpe_mean_m","x","y","yaw","cost","pose","covariance","segments"):
        if hasattr(type(x), attr):
            try:
                if not finite_all(getattr(x, attr), depth+1): return False
            except Exception: pass
    return True
def desc(x, depth=0):
    if isinstance(x, np.ndarray): return "ndarray%s %s%s" % (x.shape, x.dtype, "" if finite_all(x) else " NONFINITE")
    if isinstance(x, dict): return "{" + ", ".join("%s: %s" % (k, desc(v, depth+1)) for k, v in x.items()) + "}"
    if isinstance(x, (tuple, list)) and depth < 2: return "(" + ", ".join(desc(v, depth+1) for v in x[:6]) + (", ..." if len(x) > 6 else "") + ")"
    r = repr(x); return r if len(r) < 300 else r[:300] + "..."
R = None
try:
    exec(sys.argv[1])
    out = {"status": "ret", "desc": desc(R), "finite": finite_all(R)}
except BaseException as e:
    t = type(e); out = {"status": "exc", "type": ("cfear.Error" if t is cfear.Error else t.__name__), "msg": str(e)}
sys.stdout.flush()
print("@@RESULT@@" + json.dumps(out))
'''
OKTYPES = {"TypeError", "ValueError", "cfear.Error", "IndexError"}

def verdict(case, rc, res, err):
    expect = case.get("expect", "err")
    if rc is None: return "DEFECT", "hang (timeout 30 s)"
    if rc < 0: return "DEFECT", "crash: signal %d" % -rc
    if res is None: return "DEFECT", "no result, exit %d" % rc
    extra_err = [l for l in err.splitlines() if l.strip() and "numpy/matrixlib" not in l and "matrix subclass" not in l]
    notes = []
    if extra_err: notes.append("stderr: " + " | ".join(extra_err[:3])[:300])
    if res["status"] == "exc":
        msg = res["msg"]; t = res["type"]
        bad = []
        if t not in case.get("types", OKTYPES): bad.append("exception type " + t)
        if "\n" in msg.strip(): bad.append("multi-line message")
        if not msg.strip(): bad.append("empty message")
        names = case.get("names")
        norm = lambda x: x.lower().replace("_", " ")
        if names and not any(norm(n) in norm(msg) for n in names): bad.append("message names none of %s" % names)
        if expect == "ok": bad.append("raised but a result was expected")
        if bad: return "DEFECT", "; ".join(bad + notes)
        return "OK", "; ".join(notes)
    bad = []
    if expect == "err": bad.append("silently returned " + res["desc"])
    elif not res["finite"]: bad.append("returned non-finite " + res["desc"])
    if extra_err: bad.extend(notes)
    if bad: return "DEFECT", "; ".join(bad)
    return "OK", ""

def run(case):
    t0 = time.time()
    try:
        p = subprocess.run(["/usr/bin/python3", "-c", WRAP, case["code"]], env=ENV, capture_output=True, text=True, timeout=30, cwd="/tmp/attack/fx")
        rc, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, out, err = None, (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or ""), ""
    secs = time.time() - t0
    res = None
    for line in out.splitlines():
        if line.startswith("@@RESULT@@"): res = json.loads(line[10:])
    v, why = verdict(case, rc, res, err)
    return dict(group=case["group"], name=case["name"], code=case["code"], rc=rc, result=res,
                stderr=err[-2000:], verdict=v, why=why, secs=round(secs, 2))

if __name__ == "__main__":
    ap = argparse.ArgumentParser(); ap.add_argument("--group"); ap.add_argument("--range"); ap.add_argument("--list", action="store_true")
    ap.add_argument("--out", default="/tmp/attack/results_py.jsonl"); ap.add_argument("--budget", type=float, default=25)
    a = ap.parse_args()
    cases = [c for c in CASES if not a.group or c["group"] == a.group]
    if a.range:
        lo, hi = a.range.split(":"); cases = cases[int(lo or 0):int(hi) if hi else None]
    if a.list:
        for i, c in enumerate(cases): print(i, c["group"], c["name"])
        sys.exit()
    done = set()
    if os.path.exists(a.out):
        for l in open(a.out): r = json.loads(l); done.add((r["group"], r["name"]))
    t0 = time.time()
    with open(a.out, "a") as f:
        for c in cases:
            if (c["group"], c["name"]) in done: continue
            if time.time() - t0 > a.budget: print("budget reached; rerun to continue"); break
            r = run(c); f.write(json.dumps(r) + "\n"); f.flush()
            shown = r["result"]["msg"] if r["result"] and r["result"]["status"] == "exc" else (r["result"] or {}).get("desc", "")
            print("%-6s %-14s %-40s %s | %s" % (r["verdict"], c["group"][:14], c["name"][:40], (r["why"] or "")[:150], str(shown)[:230].replace(chr(10), "\\n")))
