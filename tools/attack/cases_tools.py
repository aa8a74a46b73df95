# Tool attack cases: (group, name, argv, expect). argv[0] is the tool's short name. Paths are
# absolute (inputs under /tmp/attack/fx) or relative to the case's fresh scratch folder (the
# output, always 'out'). expect: err | ok | any.
import os
FX = "/tmp/attack/fx"; OX = "/work/shared/data/oxford_tiny"
CASES = []
def C(group, name, argv, expect="err", setup=None):
    CASES.append(dict(group=group, name=name, argv=argv, expect=expect, setup=setup))
TRAJ = sorted(f for f in os.listdir(FX + "/traj") if not f.startswith("noperm")) if os.path.isdir(FX + "/traj") else []
GOOD = FX + "/traj/good.txt"; EST = FX + "/traj/good_est.txt"
# ---------------------------------------------------------------- cfear_eval
G = "cfear_eval"
C(G, "baseline", ["cfear_eval", "--gt", GOOD, "--est", EST], "ok")
ok_traj = {"good.txt", "good_est.txt", "bom.txt", "crlf.txt", "hex.txt", "jump_1e5.txt", "jump_5e7.txt"}
for f in TRAJ:
    ex = "ok" if f in ok_traj else "err"
    if f in ("short5.txt",): ex = "err"
    if f.startswith("tum_good") or f.startswith("boreas_good"): ex = "err"   # length/format mismatch with KITTI gt
    C(G, "est " + f, ["cfear_eval", "--gt", GOOD, "--est", FX + "/traj/" + f], ex)
for f in ["empty.txt", "garbage.bin", "nan.txt", "huge_1e308.txt", "utf16.txt", "a_folder.txt", "fifo.txt", "nul_tail.txt", "scaled_rotation.txt", "dangling.txt"]:
    C(G, "gt " + f, ["cfear_eval", "--gt", FX + "/traj/" + f, "--est", EST])
C(G, "tum vs tum", ["cfear_eval", "--gt", FX + "/traj/tum_good.txt", "--est", FX + "/traj/tum_good.txt"], "ok")
C(G, "boreas vs boreas", ["cfear_eval", "--gt", FX + "/traj/boreas_good.txt", "--est", FX + "/traj/boreas_good.txt"], "ok")
C(G, "tum vs boreas (disjoint times?)", ["cfear_eval", "--gt", FX + "/traj/tum_good.txt", "--est", FX + "/traj/boreas_good.txt"], "any")
C(G, "gt == est short5 (<100 m)", ["cfear_eval", "--gt", FX + "/traj/short5.txt", "--est", FX + "/traj/short5.txt"], "any")
C(G, "dev/zero", ["cfear_eval", "--gt", "/dev/zero", "--est", EST])
C(G, "dev/null est", ["cfear_eval", "--gt", GOOD, "--est", "/dev/null"])
C(G, "proc/self/mem", ["cfear_eval", "--gt", "/proc/self/mem", "--est", EST])
C(G, "gt missing", ["cfear_eval", "--gt", "/nonexistent/x.txt", "--est", EST])
C(G, "gt empty string", ["cfear_eval", "--gt", "", "--est", EST])
C(G, "gt newline path", ["cfear_eval", "--gt", "/tmp/a\nb", "--est", EST])
C(G, "no --est", ["cfear_eval", "--gt", GOOD])
C(G, "no args", ["cfear_eval"])
C(G, "--gt no value", ["cfear_eval", "--est", EST, "--gt"])
C(G, "unknown flag", ["cfear_eval", "--gt", GOOD, "--est", EST, "--bogus"])
C(G, "positional extra", ["cfear_eval", "--gt", GOOD, "--est", EST, "extra"])
C(G, "dup --gt", ["cfear_eval", "--gt", GOOD, "--gt", EST, "--est", EST], "any")
for v in ["0", "-1", "abc", "", "1.5", "1e3", "99999999999999999999", "10x", "0x10"]:
    C(G, "--step %r" % v, ["cfear_eval", "--gt", GOOD, "--est", EST, "--step", v])
C(G, "--step leading space", ["cfear_eval", "--gt", GOOD, "--est", EST, "--step", " 10"], "any")
C(G, "--step huge valid 10**9", ["cfear_eval", "--gt", GOOD, "--est", EST, "--step", "1000000000"], "any")
for v in ["bogus", "", "KITTI"]:
    C(G, "--protocol %r" % v, ["cfear_eval", "--gt", GOOD, "--est", EST, "--protocol", v])
for v in ["bogus", "", "tum"]:
    C(G, "--format %r" % v, ["cfear_eval", "--gt", GOOD, "--est", EST, "--format", v])
C(G, "--csv ok", ["cfear_eval", "--gt", GOOD, "--est", EST, "--csv", "out/t.csv"], "ok", setup="mkdir out")
C(G, "--csv to folder", ["cfear_eval", "--gt", GOOD, "--est", EST, "--csv", "outdir"], "err", setup="mkdir outdir")
C(G, "--csv missing parent", ["cfear_eval", "--gt", GOOD, "--est", EST, "--csv", "no/such/t.csv"])
C(G, "--csv /dev/full", ["cfear_eval", "--gt", GOOD, "--est", EST, "--csv", "/dev/full"])
C(G, "--csv over symlink", ["cfear_eval", "--gt", GOOD, "--est", EST, "--csv", "link.csv"], "err", setup="ln -s /tmp/attack/fx/victim.csv link.csv")
C(G, "--csv empty", ["cfear_eval", "--gt", GOOD, "--est", EST, "--csv", ""])
C(G, "--csv then bad est", ["cfear_eval", "--gt", GOOD, "--est", FX + "/traj/nan.txt", "--csv", "t.csv"])
C(G, "gt folder of files vs est folder", ["cfear_eval", "--gt", FX + "/traj", "--est", FX + "/traj"], "err")
C(G, "dataset gt vs results", ["cfear_eval", "--gt", OX, "--est", FX + "/res_ox"], "any")
for d in ["gt_nan", "gt_trunc", "gt_empty", "gt_garbage", "gt_folder", "ts_garbage", "ts_nonmono", "trunc_png", "empty_folder"]:
    C(G, "dataset " + d + " vs results", ["cfear_eval", "--gt", FX + "/ds/" + d, "--est", FX + "/res_ox"], "any" if d == "trunc_png" else "err")
RES = sorted(os.listdir(FX + "/res")) if os.path.isdir(FX + "/res") else []
for r in RES:
    # the results folder is an estimate against the base ground truth file
    ex = "ok" if r == "base" else ("any" if any(r.startswith(p) for p in ("keyframe_map", "scans", "status", "config", "ground_truth_kitti", "trajectory_bom", "trajectory_empty", "trajectory_garbage", "trajectory_truncated", "trajectory_missing", "trajectory_folder", "trajectory_nul", "pcd", "gt_", "partial", "sim_urban_150m", "trajectory_kitti_bom")) else "err")
    C(G, "results " + r, ["cfear_eval", "--gt", FX + "/res/base/ground_truth_kitti.txt", "--est", FX + "/res/" + r], ex)
# ---------------------------------------------------------------- cfear_render
G = "cfear_render"
C(G, "baseline", ["cfear_render", FX + "/res/base", "--out", "out"], "ok")
optional = ("ground_truth_kitti_missing", "scans_missing", "keyframe_map_missing")
unread = ("status", "config", "sim_urban_150m", "trajectory_bom", "trajectory_empty", "trajectory_garbage", "trajectory_truncated", "trajectory_missing", "trajectory_folder", "trajectory_nul", "partial")
for r in RES:
    if r == "base": continue
    if r.startswith(unread) and not r.endswith("_garbage"): continue   # files render does not read: one representative each
    ex = "ok" if (r in optional or r.startswith(unread)) else ("any" if (r.endswith("bom_crlf") or r in ("pcd_ascii_nan", "scans_header_only")) else "err")
    C(G, "results " + r, ["cfear_render", FX + "/res/" + r, "--out", "out"], ex)
C(G, "results missing", ["cfear_render", "/nonexistent/res", "--out", "out"])
C(G, "results is a file", ["cfear_render", FX + "/res/base/trajectory_kitti.txt", "--out", "out"])
C(G, "results /dev/zero", ["cfear_render", "/dev/zero", "--out", "out"])
C(G, "results empty folder", ["cfear_render", FX + "/ds/empty_folder", "--out", "out"])
C(G, "no args", ["cfear_render"])
C(G, "unknown flag", ["cfear_render", FX + "/res/base", "--bogus"])
C(G, "--out is a file", ["cfear_render", FX + "/res/base", "--out", "f"], "err", setup="echo x > f")
C(G, "--out /dev/null", ["cfear_render", FX + "/res/base", "--out", "/dev/null"])
C(G, "--out no value", ["cfear_render", FX + "/res/base", "--out"])
C(G, "--out under missing parent", ["cfear_render", FX + "/res/base", "--out", "no/such/dir"], "any")
C(G, "--out existing png is symlink", ["cfear_render", FX + "/res/base", "--out", "out"], "err", setup="mkdir out && ln -s /tmp/attack/fx/victim.png out/trajectory.png")
for nm, extra, ex in [("--scan ok", ["--scan", OX, "--index", "0"], "ok"), ("--index 11", ["--scan", OX, "--index", "11"], "err"),
                      ("--index -1", ["--scan", OX, "--index", "-1"], "any"), ("--index abc", ["--scan", OX, "--index", "abc"], "err"),
                      ("--index 1e30", ["--scan", OX, "--index", "99999999999999999999999"], "err"), ("--index missing", ["--scan", OX], "any"),
                      ("--scan missing", ["--scan", "/nonexistent", "--index", "0"], "err"), ("--scan trunc_png idx3", ["--scan", FX + "/ds/trunc_png", "--index", "3"], "err"),
                      ("--scan garbage_png idx3", ["--scan", FX + "/ds/garbage_png", "--index", "3"], "err"), ("--index without --scan", ["--index", "0"], "err")]:
    C(G, nm, ["cfear_render", FX + "/res/base", "--out", "out"] + extra, ex)
# ---------------------------------------------------------------- cfear_odometry
G = "cfear_odometry"
SIM = ["cfear_odometry", "--simulate", "urban", "--length-m", "20", "--out", "out", "--quiet"]
C(G, "baseline sim", SIM, "ok")
CFG = sorted(os.listdir(FX + "/cfg")) if os.path.isdir(FX + "/cfg") else []
cfg_ok = {"good.cfg", "empty.cfg", "bom.cfg", "crlf.cfg", "only_comment.cfg", "dup_key.cfg"}
for f in CFG:
    C(G, "--config " + f, SIM + ["--config", FX + "/cfg/" + f], "ok" if f in cfg_ok else ("any" if f == "dup_key.cfg" else "err"))
for p in ["/dev/zero", "/dev/null", "/nonexistent.cfg", FX + "/traj/fifo.txt", FX + "/traj/dangling.txt", FX + "/traj/good.txt", FX + "/res/base/config.txt", ""]:
    C(G, "--config %s" % (p or "''"), SIM + ["--config", p], "ok" if p.endswith("res/base/config.txt") else "err")
for s in ["k=0", "k=abc", "nosuch=1", "k", "=5", "k=12,,z_min=60", "z_min=nan", "z_min=1e308", "cost=p2l\nk=3", "k=12,k=13", "", ",", "k= 12", "max_keyframes=1000000"]:
    C(G, "--set %r" % s, SIM + ["--set", s], "any" if s in ("k=12,k=13", "k= 12") else "err")
for nm, args in [("preset bogus", ["--preset", "bogus"]), ("preset ''", ["--preset", ""]), ("dataset bogus", ["--dataset", "bogus"]),
                 ("length nan", ["--length-m", "nan"]), ("length -1", ["--length-m", "-1"]), ("length 0", ["--length-m", "0"]),
                 ("length 1e308", ["--length-m", "1e308"]), ("length abc", ["--length-m", "abc"]), ("length ''", ["--length-m", ""]),
                 ("length inf", ["--length-m", "inf"]), ("length 1e9", ["--length-m", "1e9"]), ("length 20x", ["--length-m", "20x"]),
                 ("seed -1", ["--seed", "-1"]), ("seed abc", ["--seed", "abc"]), ("seed 2^32", ["--seed", "4294967296"]), ("seed 1.5", ["--seed", "1.5"]),
                 ("max-scans -1", ["--max-scans", "-1"]), ("max-scans abc", ["--max-scans", "abc"]), ("max-scans 0", ["--max-scans", "0"]),
                 ("max-scans 1e30", ["--max-scans", "1000000000000000000000000000000"]),
                 ("decode-threads 0", ["--decode-threads", "0"]), ("decode-threads -1", ["--decode-threads", "-1"]),
                 ("decode-threads 100000", ["--decode-threads", "100000"]), ("decode-threads abc", ["--decode-threads", "abc"]),
                 ("simulate bogus", ["--simulate", "bogus"]), ("unknown flag", ["--bogus"]), ("--out no value", ["--out"]),
                 ("positional + simulate", [OX]), ("--trajectory with length", ["--trajectory", GOOD, "--max-scans", "3"])]:
    ex = "any" if nm in ("max-scans 0", "decode-threads 100000", "max-scans 1e30") else "err"
    C(G, nm, SIM + args, ex)
C(G, "no args", ["cfear_odometry"])
C(G, "--out is a file", ["cfear_odometry", "--simulate", "urban", "--length-m", "20", "--out", "f", "--quiet"], "err", setup="echo x > f")
C(G, "--out non-empty no --force", SIM, "err", setup="mkdir out && echo x > out/keep.txt")
C(G, "--out /dev/null", ["cfear_odometry", "--simulate", "urban", "--length-m", "20", "--out", "/dev/null", "--quiet"])
C(G, "--out /proc/x", ["cfear_odometry", "--simulate", "urban", "--length-m", "20", "--out", "/proc/x", "--quiet"])
C(G, "--out '' ", ["cfear_odometry", "--simulate", "urban", "--length-m", "20", "--out", "", "--quiet"])
C(G, "--force over file named like output", SIM + ["--force"], "any", setup="mkdir -p out/trajectory_kitti.txt")
DS = sorted(os.listdir(FX + "/ds")) if os.path.isdir(FX + "/ds") else []
for d in DS:
    ex = "any" if d in ("ts_crlf", "ts_bom", "gt_crlf_bom") else "err"
    C(G, "dataset " + d, ["cfear_odometry", FX + "/ds/" + d, "--out", "out", "--quiet"], ex)
C(G, "dataset /dev/zero", ["cfear_odometry", "/dev/zero", "--out", "out", "--quiet"])
C(G, "dataset missing", ["cfear_odometry", "/nonexistent", "--out", "out", "--quiet"])
C(G, "dataset boreas on oxford", ["cfear_odometry", OX, "--dataset", "boreas", "--out", "out", "--quiet"])
for f in ["jump_5e7.txt", "empty.txt", "garbage.bin", "nan.txt", "huge_1e308.txt", "utf16.txt", "a_folder.txt", "tum_nonmono.txt", "short5.txt", "all_zero.txt", "dangling.txt"]:
    C(G, "--trajectory " + f, ["cfear_odometry", "--simulate", "urban", "--trajectory", FX + "/traj/" + f, "--out", "out", "--quiet", "--max-scans", "5"], "any" if f == "short5.txt" else "err")
C(G, "--trajectory @ empty name", ["cfear_odometry", "--simulate", "urban", "--trajectory", GOOD + "@", "--out", "out", "--quiet", "--max-scans", "3"], "any")
C(G, "--trajectory @../evil name", ["cfear_odometry", "--simulate", "urban", "--trajectory", GOOD + "@../../evil", "--quiet", "--max-scans", "3"], "err")
C(G, "--trajectory @/abs name", ["cfear_odometry", "--simulate", "urban", "--trajectory", GOOD + "@/tmp/attack/fx/evil_abs", "--quiet", "--max-scans", "3"], "err")
# ---------------------------------------------------------------- cfear_study plan
G = "cfear_study"
C(G, "plan baseline", ["cfear_study", "plan", FX + "/study/good.yaml", "--out", "out"], "ok")
ST = sorted(os.listdir(FX + "/study")) if os.path.isdir(FX + "/study") else []
st_ok = {"good.yaml", "bom.yaml", "crlf.yaml", "grid_range_huge.yaml"}
for f in ST:
    if f == "good.yaml": continue
    ex = "any" if f in ("bom.yaml", "crlf.yaml", "only_comment.yaml", "tabs.yaml", "output_abs_etc.yaml", "output_newline.yaml", "root_hostile_ds.yaml", "utf16.yaml") else "err"
    C(G, "plan " + f, ["cfear_study", "plan", FX + "/study/" + f] + ([] if f.startswith("output_") else ["--out", "out"]), ex)
for nm, argv in [("plan missing", ["plan", "/nonexistent.yaml"]), ("plan /dev/zero", ["plan", "/dev/zero"]), ("plan no file", ["plan"]),
                 ("bogus command", ["bogus", FX + "/study/good.yaml"]), ("no args", []), ("plan unknown flag", ["plan", FX + "/study/good.yaml", "--bogus"]),
                 ("run --jobs 0", ["run", FX + "/study/good.yaml", "--jobs", "0", "--out", "out"]), ("run --jobs abc", ["run", FX + "/study/good.yaml", "--jobs", "abc", "--out", "out"]),
                 ("run --task 99", ["run", FX + "/study/good.yaml", "--task", "99", "--out", "out"]), ("run --task -1", ["run", FX + "/study/good.yaml", "--task", "-1", "--out", "out"]),
                 ("report missing folder", ["report", "/nonexistent"]), ("report empty folder", ["report", FX + "/ds/empty_folder", "--report", "rep"]),
                 ("report garbage folder", ["report", FX + "/res/scans_garbage", "--report", "rep"])]:
    C(G, nm, ["cfear_study"] + argv, "err")
# ---------------------------------------------------------------- cfear_convert / cfear_simulate (flags + hostile inputs)
G = "cfear_convert"
C(G, "baseline", ["cfear_convert", OX, "out", "--limit", "2", "--quiet"], "ok")
for nm, extra in [("k 0", ["--k", "0"]), ("k -1", ["--k", "-1"]), ("k abc", ["--k", "abc"]), ("k 5000", ["--k", "5000"]), ("z-min 300", ["--z-min", "300"]),
                  ("z-min nan", ["--z-min", "nan"]), ("min-distance -1", ["--min-distance", "-1"]), ("resolution -1", ["--resolution", "-1"]),
                  ("resolution 0", ["--resolution", "0"]), ("resolution nan", ["--resolution", "nan"]), ("resolution 1e308", ["--resolution", "1e308"]),
                  ("limit -1", ["--limit", "-1"]), ("limit abc", ["--limit", "abc"]), ("dataset bogus", ["--dataset", "bogus"]), ("unknown", ["--bogus"])]:
    C(G, nm, ["cfear_convert", OX, "out", "--limit", "2", "--quiet"] + extra)
for d in ["trunc_png", "garbage_png", "gt_nan", "ts_garbage", "empty_folder", "png_swapped_names"]:
    C(G, "dataset " + d, ["cfear_convert", FX + "/ds/" + d, "out", "--quiet"])
C(G, "output is a file", ["cfear_convert", OX, "f", "--limit", "2", "--quiet"], "err", setup="echo x > f")
G = "cfear_simulate"
C(G, "baseline", ["cfear_simulate", "--length-m", "10", "--quiet", "out"], "ok")
for nm, extra in [("length nan", ["--length-m", "nan"]), ("length -5", ["--length-m", "-5"]), ("length 1e308", ["--length-m", "1e308"]), ("format bogus", ["--format", "bogus"]),
                  ("sensor bogus", ["--sensor", "bogus"]), ("vehicles -1", ["--moving-vehicles", "-1"]), ("vehicles 1e9", ["--moving-vehicles", "1000000000"]),
                  ("seed abc", ["--seed", "abc"]), ("scene bogus", ["--scene", "bogus"]), ("max-scans -1", ["--max-scans", "-1"]),
                  ("trajectory garbage", ["--trajectory", FX + "/traj/garbage.bin"]), ("trajectory nan", ["--trajectory", FX + "/traj/nan.txt"]),
                  ("trajectory utf16", ["--trajectory", FX + "/traj/utf16.txt"]), ("trajectory jump 5e7 m at frame 50", ["--trajectory", FX + "/traj/jump_5e7.txt", "--max-scans", "60"]), ("trajectory folder", ["--trajectory", FX + "/traj/a_folder.txt"])]:
    C(G, nm, ["cfear_simulate", "--length-m", "10", "--quiet"] + extra + ["out"], "any" if nm.endswith("(any)") else "err")
C(G, "no output folder", ["cfear_simulate", "--length-m", "10"])
C(G, "output is a file", ["cfear_simulate", "--length-m", "10", "--quiet", "f"], "err", setup="echo x > f")
