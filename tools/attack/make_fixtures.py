#!/usr/bin/python3
"""Creates hostile files under /tmp/attack/fx (idempotent)."""
import os, shutil, random, struct
FX = "/tmp/attack/fx"; OX = "/work/shared/data/oxford_tiny"
ORA = "/work/shared/data/cfear_eval_oracle/oxford_cfear-3-p2d_job1"
os.makedirs(FX, exist_ok=True)
def w(name, data, mode="wb"):
    p = os.path.join(FX, name); os.makedirs(os.path.dirname(p), exist_ok=True)
    with open(p, mode) as f: f.write(data)
    return p
rnd = random.Random(3)
kitti = open(ORA + "/gt/01.txt", "rb").read()
klines = kitti.splitlines(True)
# ---- trajectory files
w("traj/good.txt", kitti)
w("traj/good_est.txt", open(ORA + "/est/01.txt", "rb").read())
w("traj/short5.txt", b"".join(klines[:5]))
w("traj/empty.txt", b"")
w("traj/whitespace.txt", b"   \n\n\t\n")
w("traj/truncated_mid_line.txt", kitti[: len(kitti) // 2 + 7])
w("traj/truncated_mid_number.txt", b"".join(klines[:100]) + klines[100][:9])
w("traj/garbage.bin", bytes(rnd.getrandbits(8) for _ in range(20000)))
w("traj/bom.txt", b"\xef\xbb\xbf" + kitti)
w("traj/crlf.txt", kitti.replace(b"\n", b"\r\n"))
w("traj/cr_only.txt", kitti.replace(b"\n", b"\r"))
w("traj/nul_in_line.txt", b"".join(klines[:50]) + klines[50].replace(b" ", b"\x00", 1) + b"".join(klines[51:]))
w("traj/nul_tail.txt", kitti + b"\x00" * 100)
w("traj/nan.txt", b"".join(klines[:50]) + b"nan " + klines[50].split(b" ", 1)[1] + b"".join(klines[51:]))
w("traj/inf.txt", b"".join(klines[:50]) + b"0 0 0 inf 0 1 0 0 0 0 1 0\n" + b"".join(klines[51:]))
w("traj/huge_1e308.txt", b"".join(klines[:50]) + b"1 0 0 1e308 0 1 0 0 0 0 1 0\n" + b"".join(klines[51:]))
w("traj/overflow_1e999.txt", b"".join(klines[:50]) + b"1 0 0 1e999 0 1 0 0 0 0 1 0\n" + b"".join(klines[51:]))
w("traj/11_numbers.txt", b"".join(klines[:50]) + b" ".join(klines[50].split()[:11]) + b"\n" + b"".join(klines[51:]))
w("traj/mixed_12_13.txt", b"".join(klines[:50]) + b"12345 " + klines[50] + b"".join(klines[51:]))
w("traj/word.txt", b"".join(klines[:50]) + b"abc " + b" ".join(klines[50].split()[1:]) + b"\n" + b"".join(klines[51:]))
w("traj/hex.txt", b"".join(klines[:50]) + b"0x1p0 0 0 0 0 1 0 0 0 0 1 0\n" + b"".join(klines[51:]))
w("traj/scaled_rotation.txt", b"".join(kl.replace(b"", b"") for kl in klines[:50]) + b"2 0 0 0 0 2 0 0 0 0 2 0\n" + b"".join(klines[51:]))
w("traj/all_zero.txt", b"0 0 0 0 0 0 0 0 0 0 0 0\n" * 500)
w("traj/long_line.txt", b"1 " * 5_000_000 + b"\n")
w("traj/comment.txt", b"# a comment\n" + kitti)
w("traj/utf16.txt", kitti.decode().encode("utf-16"))
# TUM & Boreas with times
tum = []; bor = []
for i in range(300):
    tum.append("%d.%06d %f 0 0 0 0 0 1\n" % (1600000000 + i // 4, (i % 4) * 250000, i * 2.5))
    bor.append("%d 1 0 0 %f 0 1 0 0 0 0 1 0\n" % (1600000000000000 + i * 250000, i * 2.5))
w("traj/tum_good.txt", "".join(tum), "w")
w("traj/tum_nonmono.txt", "".join(tum[:100] + [tum[50]] + tum[100:]), "w")
w("traj/tum_reversed.txt", "".join(reversed(tum)), "w")
w("traj/tum_dup.txt", "".join(tum[:100] + [tum[99]] + tum[100:]), "w")
w("traj/tum_quat_zero.txt", "".join(tum[:10] + ["1600000099.0 1 0 0 0 0 0 0\n"] + tum[10:]), "w")
w("traj/tum_quat_nan.txt", "".join(tum[:10] + ["1600000099.0 1 0 0 nan 0 0 1\n"] + tum[10:]), "w")
w("traj/tum_time_nan.txt", "".join(tum[:10] + ["nan 1 0 0 0 0 0 1\n"] + tum[10:]), "w")
w("traj/tum_time_huge.txt", "".join(tum[:10] + ["1e300 1 0 0 0 0 0 1\n"] + tum[10:]), "w")
w("traj/boreas_good.txt", "".join(bor), "w")
w("traj/boreas_nonmono.txt", "".join(bor[:100] + [bor[20]] + bor[100:]), "w")
w("traj/boreas_time_float.txt", "".join(bor[:10] + ["1600000000000000.5 1 0 0 0 0 1 0 0 0 0 1 0\n"] + bor[10:]), "w")
w("traj/boreas_time_huge.txt", "".join(bor[:10] + ["99999999999999999999 1 0 0 0 0 1 0 0 0 0 1 0\n"] + bor[10:]), "w")
w("traj/boreas_time_neg.txt", "".join(bor[:10] + ["-5 1 0 0 0 0 1 0 0 0 0 1 0\n"] + bor[10:]), "w")
os.makedirs(FX + "/traj/a_folder.txt", exist_ok=True)
if not os.path.lexists(FX + "/traj/dangling.txt"): os.symlink("/nonexistent/x", FX + "/traj/dangling.txt")
if not os.path.lexists(FX + "/traj/loop.txt"): os.symlink(FX + "/traj/loop.txt", FX + "/traj/loop.txt")
if not os.path.exists(FX + "/traj/fifo.txt"): os.mkfifo(FX + "/traj/fifo.txt")
# unreadable (we may be root; then it is readable anyway)
p = w("traj/noperm.txt", kitti); os.chmod(p, 0)
# ---- config files
good_cfg = "k = 12\nz_min = 60\n"
w("cfg/good.cfg", good_cfg, "w")
w("cfg/empty.cfg", b"")
w("cfg/garbage.bin", bytes(rnd.getrandbits(8) for _ in range(5000)))
w("cfg/bom.cfg", b"\xef\xbb\xbf" + good_cfg.encode())
w("cfg/crlf.cfg", good_cfg.replace("\n", "\r\n"), "w")
w("cfg/nul.cfg", b"k = 1\x002\nz_min = 60\n")
w("cfg/truncated.cfg", b"k = 12\nz_mi")
w("cfg/no_value.cfg", b"k =\n")
w("cfg/no_equals.cfg", b"k 12\n")
w("cfg/unknown_key.cfg", b"nosuch = 1\n")
w("cfg/dup_key.cfg", b"k = 12\nk = 13\n")
w("cfg/k_nan.cfg", b"k = nan\n")
w("cfg/k_float.cfg", b"k = 12.5\n")
w("cfg/k_huge.cfg", b"k = 99999999999999999999999\n")
w("cfg/zmin_nan.cfg", b"z_min = nan\n")
w("cfg/zmin_inf.cfg", b"z_min = inf\n")
w("cfg/zmin_neg.cfg", b"z_min = -5\n")
w("cfg/res_1e308.cfg", b"grid_resolution_m = 1e308\n" if True else b"")
w("cfg/utf16.cfg", good_cfg.encode("utf-16"))
w("cfg/huge_2MB.cfg", b"# " + b"x" * 2_000_000 + b"\n")
w("cfg/long_value.cfg", b"cost = " + b"p" * 100000 + b"\n")
w("cfg/section.cfg", b"[section]\nk = 12\n")
w("cfg/yaml.cfg", b"k: 12\n")
w("cfg/only_comment.cfg", b"# nothing\n")
os.makedirs(FX + "/cfg/folder.cfg", exist_ok=True)
# ---- hostile dataset folders (Oxford layout)
def oxcopy(name, mutate):
    d = os.path.join(FX, "ds", name)
    if os.path.exists(d): shutil.rmtree(d)
    os.makedirs(d + "/radar"); os.makedirs(d + "/gt")
    for f in sorted(os.listdir(OX + "/radar")): shutil.copy(OX + "/radar/" + f, d + "/radar/" + f)
    shutil.copy(OX + "/radar.timestamps", d); shutil.copy(OX + "/gt/radar_odometry.csv", d + "/gt/")
    mutate(d); return d
pngs = sorted(os.listdir(OX + "/radar"))
def trunc_png(d): p = d + "/radar/" + pngs[3]; b = open(p, "rb").read(); open(p, "wb").write(b[: len(b) // 2])
def empty_png(d): open(d + "/radar/" + pngs[3], "wb").close()
def garbage_png(d): open(d + "/radar/" + pngs[3], "wb").write(bytes(rnd.getrandbits(8) for _ in range(5000)))
def header_only_png(d): p = d + "/radar/" + pngs[3]; b = open(p, "rb").read(); open(p, "wb").write(b[:33])
def flip_bytes_png(d):
    p = d + "/radar/" + pngs[3]; b = bytearray(open(p, "rb").read())
    for i in range(2000, len(b), 997): b[i] ^= 0x5A
    open(p, "wb").write(bytes(b))
def png_is_folder(d): os.remove(d + "/radar/" + pngs[3]); os.makedirs(d + "/radar/" + pngs[3])
def ts_garbage(d): open(d + "/radar.timestamps", "wb").write(b"\x00\xffgarbage\n")
def ts_empty(d): open(d + "/radar.timestamps", "wb").close()
def ts_crlf(d): b = open(d + "/radar.timestamps", "rb").read(); open(d + "/radar.timestamps", "wb").write(b.replace(b"\n", b"\r\n"))
def ts_bom(d): b = open(d + "/radar.timestamps", "rb").read(); open(d + "/radar.timestamps", "wb").write(b"\xef\xbb\xbf" + b)
def ts_nonmono(d):
    l = open(d + "/radar.timestamps").read().splitlines(True); l[3], l[4] = l[4], l[3]; open(d + "/radar.timestamps", "w").write("".join(l))
def gt_trunc(d): p = d + "/gt/radar_odometry.csv"; b = open(p, "rb").read(); open(p, "wb").write(b[: len(b) // 2 + 11])
def gt_empty(d): open(d + "/gt/radar_odometry.csv", "wb").close()
def gt_header_only(d): p = d + "/gt/radar_odometry.csv"; b = open(p, "rb").read(); open(p, "wb").write(b.splitlines(True)[0])
def gt_nan(d):
    p = d + "/gt/radar_odometry.csv"; l = open(p).read().splitlines(True)
    for i in range(1, len(l)):
        f = l[i].split(","); f[2] = "nan"; l[i] = ",".join(f)
    open(p, "w").write("".join(l))
def gt_garbage(d): open(d + "/gt/radar_odometry.csv", "wb").write(bytes(rnd.getrandbits(8) for _ in range(5000)))
def gt_crlf_bom(d): p = d + "/gt/radar_odometry.csv"; b = open(p, "rb").read(); open(p, "wb").write(b"\xef\xbb\xbf" + b.replace(b"\n", b"\r\n"))
def gt_folder(d): os.remove(d + "/gt/radar_odometry.csv"); os.makedirs(d + "/gt/radar_odometry.csv")
def no_scans(d):
    for f in pngs: os.remove(d + "/radar/" + f)
def png_renamed_nonnum(d): os.rename(d + "/radar/" + pngs[3], d + "/radar/abc.png")
def png_swapped_names(d):
    a, b = d + "/radar/" + pngs[3], d + "/radar/" + pngs[4]
    os.rename(a, a + ".t"); os.rename(b, a); os.rename(a + ".t", b)
def png_duplicate(d): shutil.copy(d + "/radar/" + pngs[3], d + "/radar/" + pngs[4])
for n, m in [("trunc_png", trunc_png), ("empty_png", empty_png), ("garbage_png", garbage_png), ("header_only_png", header_only_png),
             ("flip_bytes_png", flip_bytes_png), ("png_is_folder", png_is_folder), ("ts_garbage", ts_garbage), ("ts_empty", ts_empty),
             ("ts_crlf", ts_crlf), ("ts_bom", ts_bom), ("ts_nonmono", ts_nonmono), ("gt_trunc", gt_trunc), ("gt_empty", gt_empty),
             ("gt_header_only", gt_header_only), ("gt_nan", gt_nan), ("gt_garbage", gt_garbage), ("gt_crlf_bom", gt_crlf_bom),
             ("gt_folder", gt_folder), ("no_scans", no_scans), ("png_renamed_nonnum", png_renamed_nonnum),
             ("png_swapped_names", png_swapped_names), ("png_duplicate", png_duplicate)]:
    oxcopy(n, m)
os.makedirs(FX + "/ds/empty_folder", exist_ok=True)
print("fixtures in", FX)
