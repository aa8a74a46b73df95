#!/usr/bin/python3
"""Runs the tool attack cases of cases_tools.py, each in a fresh scratch folder (30 s timeout).
usage: run_tools.py [--group G] [--budget S]   -> appends to results_tools.jsonl; report_tools.py judges"""
import json, os, subprocess, sys, time, argparse, shutil, resource
sys.path.insert(0, "/tmp/attack")
from cases_tools import CASES
T = "/work/main/build/tools"; FX = "/tmp/attack/fx"; TW = FX + "/tw"
def snapshot_fx():
    out = set()
    for root, dirs, files in os.walk(FX):
        if root == FX: dirs[:] = [d for d in dirs if d not in ("tw", "w") and not d.startswith("tmp")]
        for n in dirs + files: out.add(os.path.join(root, n))
    for extra in ["/etc/cfear_attack", "/tmp/evil", "/tmp/attack/evil"]:
        if os.path.lexists(extra): out.add(extra)
    return out
def snapshot(d):
    out = set()
    for root, dirs, files in os.walk(d):
        for n in dirs + files: out.add(os.path.relpath(os.path.join(root, n), d))
    return out
def limits(): resource.setrlimit(resource.RLIMIT_AS, (8 << 30, 8 << 30))

def verdict(case, r):
    tool = case["argv"][0]; ex = case["expect"]
    if r["rc"] is None: return "DEFECT", "hang (killed after 30 s)"
    if r["rc"] < 0 or r["rc"] >= 128: return "DEFECT", "crash (rc %d)" % r["rc"]
    lines = [l for l in r["stderr"].splitlines() if l.strip()]
    nlines = r.get("nlines", len(lines))
    if case["name"] != "baseline":  # the known VTK noise of every drift figure is judged once, in the baseline case
        lines = [l for l in lines if "vtkContext2D.cxx:180" not in l]; nlines -= r.get("nvtk", 0)
    bad = []
    if r["outside"]: bad.append("files written outside the output folder: %s" % r["outside"][:3])
    if r["rc"] != 0:
        if ex == "ok": bad.append("failed (rc %d) where a result was expected" % r["rc"])
        if nlines != 1: bad.append("%d stderr lines" % nlines)
        if not lines or not lines[0].startswith(tool + ": error: "): bad.append("stderr does not start with '%s: error: '" % tool)
        if r["left"]: bad.append("left behind: %s" % r["left"][:4])
    else:
        if ex == "err": bad.append("exit 0 (silently accepted)")
        if any(("warn" in l.lower() or "error" in l.lower() or "err|" in l.lower()) for l in lines): bad.append("exit 0 with warnings/errors on stderr")
        if any(".partial." in x for x in r["left"]): bad.append("partial folder left: %s" % r["left"][:3])
    return ("DEFECT" if bad else "OK"), "; ".join(bad)

def run(i, case):
    d = os.path.join(TW, "c%03d" % i)
    if os.path.exists(d): shutil.rmtree(d)
    os.makedirs(d)
    if case.get("setup"): subprocess.run(case["setup"], shell=True, cwd=d, check=True)
    before = snapshot(d); fx0 = snapshot_fx()
    argv = [T + "/" + case["argv"][0]] + case["argv"][1:]
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    t0 = time.time()
    try:
        p = subprocess.run(argv, cwd=d, capture_output=True, timeout=30, preexec_fn=limits, env=env)
        rc, so, se = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, so, se = None, e.stdout or b"", e.stderr or b""
    secs = time.time() - t0
    left = sorted(snapshot(d) - before); outside = sorted(snapshot_fx() - fx0)
    r = dict(group=case["group"], name=case["name"], argv=case["argv"], setup=case.get("setup"), rc=rc,
             stdout=so.decode(errors="replace")[-1500:], stderr=se.decode(errors="replace")[:6000], nlines=len([l for l in se.decode(errors="replace").splitlines() if l.strip()]),
             nvtk=len([l for l in se.decode(errors="replace").splitlines() if "vtkContext2D.cxx:180" in l]), left=left, outside=outside, secs=round(secs, 2))
    r["verdict"], r["why"] = verdict(case, r)
    return r

if __name__ == "__main__":
    ap = argparse.ArgumentParser(); ap.add_argument("--group"); ap.add_argument("--budget", type=float, default=25)
    ap.add_argument("--out", default="/tmp/attack/results_tools.jsonl"); a = ap.parse_args()
    done = set()
    if os.path.exists(a.out):
        for l in open(a.out): x = json.loads(l); done.add((x["group"], x["name"]))
    t0 = time.time()
    with open(a.out, "a") as f:
        for i, c in enumerate(CASES):
            if a.group and c["group"] != a.group: continue
            if (c["group"], c["name"]) in done: continue
            if time.time() - t0 > a.budget: print("budget reached; rerun to continue"); break
            r = run(i, c); f.write(json.dumps(r) + "\n"); f.flush()
            print("%-6s %-14s %-38s rc=%s %s | %s" % (r["verdict"], c["group"], c["name"][:38], r["rc"], r["why"][:140], r["stderr"].strip().replace("\n", " \\n ")[:220]))
