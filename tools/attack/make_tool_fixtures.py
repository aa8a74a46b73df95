#!/usr/bin/python3
"""Hostile results folders (for cfear_render / cfear_eval) and study files (cfear_study plan)."""
import os, shutil, subprocess, random
FX = "/tmp/attack/fx"; T = "/work/main/build/tools"
rnd = random.Random(5)
base = FX + "/res/base"
if not os.path.exists(base + "/status.txt"):
    os.makedirs(FX + "/res", exist_ok=True)
    subprocess.run([T + "/cfear_odometry", "--simulate", "urban", "--length-m", "150", "--out", base, "--quiet"], check=True, timeout=58)
files = sorted(os.listdir(base)); print(files)
def rescopy(name, mutate):
    d = FX + "/res/" + name
    if os.path.exists(d): shutil.rmtree(d)
    shutil.copytree(base, d); mutate(d)
def wr(p, data): open(p, "wb").write(data)
def rd(p): return open(p, "rb").read()
G = lambda n: bytes(rnd.getrandbits(8) for _ in range(n))
muts = {}
for f in ["trajectory_kitti.txt", "ground_truth_kitti.txt", "scans.csv", "keyframe_map.pcd", "sim_urban_150m.txt", "status.txt", "config.txt", "trajectory.tum"]:
    s = f.split(".")[0]
    muts[s + "_empty"] = lambda d, f=f: wr(d + "/" + f, b"")
    muts[s + "_garbage"] = lambda d, f=f: wr(d + "/" + f, G(4000))
    muts[s + "_truncated"] = lambda d, f=f: wr(d + "/" + f, rd(d + "/" + f)[: len(rd(d + "/" + f)) // 2 + 3])
    muts[s + "_missing"] = lambda d, f=f: os.remove(d + "/" + f)
    muts[s + "_folder"] = lambda d, f=f: (os.remove(d + "/" + f), os.makedirs(d + "/" + f))
    muts[s + "_nul"] = lambda d, f=f: wr(d + "/" + f, rd(d + "/" + f)[:200] + b"\x00" + rd(d + "/" + f)[201:])
    muts[s + "_bom_crlf"] = lambda d, f=f: wr(d + "/" + f, b"\xef\xbb\xbf" + rd(d + "/" + f).replace(b"\n", b"\r\n"))
def kitti_nan(d):
    l = rd(d + "/trajectory_kitti.txt").splitlines(True); l[5] = b"nan " + l[5].split(b" ", 1)[1]; wr(d + "/trajectory_kitti.txt", b"".join(l))
def kitti_1e300(d):
    l = rd(d + "/trajectory_kitti.txt").splitlines(True); l[5] = b"1 0 0 1e300 0 1 0 0 0 0 1 0\n"; wr(d + "/trajectory_kitti.txt", b"".join(l))
def kitti_one_pose(d): wr(d + "/trajectory_kitti.txt", rd(d + "/trajectory_kitti.txt").splitlines(True)[0])
def gt_shorter(d): wr(d + "/ground_truth_kitti.txt", b"".join(rd(d + "/ground_truth_kitti.txt").splitlines(True)[:-10]))
def gt_bottom_scaled(d):
    l = rd(d + "/ground_truth_kitti.txt").splitlines(True); l[5] = b"2 0 0 0 0 2 0 0 0 0 2 0\n"; wr(d + "/ground_truth_kitti.txt", b"".join(l))
def pcd_huge_points(d):
    import re; b = rd(d + "/keyframe_map.pcd"); b = re.sub(rb"WIDTH \d+", b"WIDTH 999999999999", b, 1); b = re.sub(rb"POINTS \d+", b"POINTS 999999999999", b, 1)
    wr(d + "/keyframe_map.pcd", b)
def pcd_width(d):
    b = rd(d + "/keyframe_map.pcd"); import re
    b = re.sub(rb"WIDTH \d+", b"WIDTH 000000000010", b, 1); wr(d + "/keyframe_map.pcd", b)
def pcd_ascii_nan(d):
    wr(d + "/keyframe_map.pcd", b"# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\nnan nan nan\n1e38 1e38 0\n")
def pcd_negative(d):
    b = rd(d + "/keyframe_map.pcd"); import re
    b = re.sub(rb"WIDTH \d+", b"WIDTH -5", b, 1); b = re.sub(rb"POINTS \d+", b"POINTS -5", b, 1); wr(d + "/keyframe_map.pcd", b)
def scans_nan(d):
    l = rd(d + "/scans.csv").splitlines(True); f = l[5].split(b","); f[1] = b"nan"; f[6] = b"inf"; l[5] = b",".join(f); wr(d + "/scans.csv", b"".join(l))
def scans_header_only(d): wr(d + "/scans.csv", rd(d + "/scans.csv").splitlines(True)[0])
def scans_neg_ms(d):
    l = rd(d + "/scans.csv").splitlines(True)
    for i in range(1, len(l)):
        f = l[i].split(b","); f[6] = b"-1e308"; l[i] = b",".join(f)
    wr(d + "/scans.csv", b"".join(l))
def scans_huge_ms(d):
    l = rd(d + "/scans.csv").splitlines(True)
    for i in range(1, len(l)):
        f = l[i].split(b","); f[11] = b"1e300"; l[i] = b",".join(f)
    wr(d + "/scans.csv", b"".join(l))
def all_empty(d):
    for f in os.listdir(d): os.remove(d + "/" + f)
def partial_status(d): wr(d + "/status.txt", b"status interrupted\nscans 3 of 120\n")
def link_out(d): os.remove(d + "/trajectory_kitti.txt"); os.symlink("/dev/zero", d + "/trajectory_kitti.txt")
muts.update(kitti_nan=kitti_nan, kitti_1e300=kitti_1e300, kitti_one_pose=kitti_one_pose, gt_shorter=gt_shorter, gt_bottom_scaled=gt_bottom_scaled,
            pcd_huge_points=pcd_huge_points, pcd_width=pcd_width, pcd_ascii_nan=pcd_ascii_nan, pcd_negative=pcd_negative, scans_nan=scans_nan,
            scans_header_only=scans_header_only, scans_neg_ms=scans_neg_ms, scans_huge_ms=scans_huge_ms, all_empty=all_empty,
            partial_status=partial_status, kitti_link_devzero=link_out)
for n, m in muts.items(): rescopy(n, m)
print(len(muts), "results folders")
# ---- study files
S = FX + "/study"; os.makedirs(S, exist_ok=True)
good = open(S + "/good.yaml", "rb").read()
studies = {
    "empty.yaml": b"", "garbage.yaml": G(3000), "bom.yaml": b"\xef\xbb\xbf" + good, "crlf.yaml": good.replace(b"\n", b"\r\n"),
    "nul.yaml": good.replace(b"attack-good", b"attack\x00good"), "truncated.yaml": good[: len(good) // 2],
    "tabs.yaml": good.replace(b"  ", b"\t"), "only_comment.yaml": b"# nothing\n", "list_top.yaml": b"- a\n- b\n",
    "scalar_top.yaml": b"hello\n", "unknown_key.yaml": good + b"bogus: 1\n", "dup_key.yaml": good + b"study: again\n",
    "no_sequences.yaml": b"study: x\noutput: out\n", "empty_sequences.yaml": b"study: x\noutput: out\nsequences: []\n",
    "bad_study_name.yaml": good.replace(b"attack-good", b"../evil"), "bad_dataset.yaml": good.replace(b"dataset: sim", b"dataset: bogus"),
    "bad_take.yaml": good.replace(b"sim:urban:50", b"sim:urban:-50"), "take_nan.yaml": good.replace(b"sim:urban:50", b"sim:urban:nan"),
    "take_huge.yaml": good.replace(b"sim:urban:50", b"sim:urban:1e308"), "bad_seed.yaml": good.replace(b"seeds: [7]", b"seeds: [-1]"),
    "seed_str.yaml": good.replace(b"seeds: [7]", b"seeds: [abc]"), "max_scans_neg.yaml": good.replace(b"max_scans: 5", b"max_scans: -5"),
    "max_scans_float.yaml": good.replace(b"max_scans: 5", b"max_scans: 2.5"), "max_scans_huge.yaml": good.replace(b"max_scans: 5", b"max_scans: 99999999999999999999999"),
    "grid_unknown.yaml": good.replace(b"max_keyframes", b"no_such_key"), "grid_bad_value.yaml": good.replace(b"[1, 2]", b"[0, -1]"),
    "grid_nan.yaml": good.replace(b"max_keyframes: [1, 2]", b"z_min: [.nan]"), "grid_empty_list.yaml": good.replace(b"[1, 2]", b"[]"),
    "grid_dup_values.yaml": good.replace(b"[1, 2]", b"[1, 1]"), "grid_range_zero_step.yaml": good.replace(b"[1, 2]", b"{from: 1, to: 10, step: 0}"),
    "grid_range_neg_step.yaml": good.replace(b"[1, 2]", b"{from: 1, to: 10, step: -1}"), "grid_range_huge.yaml": good.replace(b"max_keyframes: [1, 2]", b"z_min: {from: 0, to: 255, step: 1e-9}"),
    "grid_range_nan_step.yaml": good.replace(b"max_keyframes: [1, 2]", b"z_min: {from: 0, to: 255, step: .nan}"),
    "grid_range_missing_to.yaml": good.replace(b"[1, 2]", b"{from: 1, step: 1}"), "grid_nested.yaml": good.replace(b"[1, 2]", b"[[1, 2]]"),
    "preset_bogus.yaml": good.replace(b"[cfear-3]", b"[bogus]"), "preset_empty.yaml": good.replace(b"[cfear-3]", b"[]"),
    "output_abs_etc.yaml": good.replace(b"output: out", b"output: /etc/cfear_attack"), "output_newline.yaml": good.replace(b"output: out", b"output: \"out\\nx\""),
    "root_missing.yaml": b"study: x\noutput: out\nsequences:\n  - dataset: oxford\n    root: /nonexistent\n",
    "root_file.yaml": b"study: x\noutput: out\nsequences:\n  - dataset: oxford\n    root: /work/shared/data/oxford_tiny/radar.timestamps\n",
    "root_hostile_ds.yaml": b"study: x\noutput: out\nmax_scans: 3\nsequences:\n  - dataset: oxford\n    root: /tmp/attack/fx/ds/trunc_png\n",
    "root_gt_nan.yaml": b"study: x\noutput: out\nmax_scans: 3\nsequences:\n  - dataset: oxford\n    root: /tmp/attack/fx/ds/gt_nan\n",
    "anchor_bomb.yaml": b"study: x\noutput: out\na: &a [1,1,1,1,1,1,1,1,1]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]\nd: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]\ne: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]\nf: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]\ng: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]\nh: [*g,*g,*g,*g,*g,*g,*g,*g,*g]\n",
    "deep_nesting.yaml": b"study: " + b"[" * 20000 + b"]" * 20000 + b"\n",
    "huge_grid.yaml": good.replace(b"max_keyframes: [1, 2]", b"max_keyframes: {from: 1, to: 1000, step: 1}\n  k: {from: 1, to: 4096, step: 1}"),
    "utf16.yaml": good.decode().encode("utf-16"), "big_2MB.yaml": good + b"# " + b"x" * 2_000_000 + b"\n",
    "sim_along_missing.yaml": good.replace(b"sim:urban:50", b"\"sim-along:/nonexistent/route.csv\""),
    "sim_along_garbage.yaml": good.replace(b"sim:urban:50", b"\"sim-along:/tmp/attack/fx/traj/garbage.bin\""),
    "settings_per_task_neg.yaml": good + b"settings_per_task: -1\n",
}
for n, b in studies.items(): wr(S + "/" + n, b)
os.makedirs(S + "/folder.yaml", exist_ok=True)
print(len(studies), "study files")
