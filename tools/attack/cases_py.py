# Python attack cases. Each: code that sets R (or raises). expect: err (must raise a clean
# exception), ok (must return something finite), any (either).
CASES = []
def C(group, name, code, expect="err", names=None, types=None):
    d = dict(group=group, name=name, code=code, expect=expect, names=names)
    if types: d["types"] = types
    CASES.append(d)

# ---------------------------------------------------------------- PolarScan
G = "PolarScan"
C(G, "baseline valid", "R = mk()", "ok")
for nm, expr in [("float64", "good_args()['intensity'].astype(np.float64)"),
                 ("int16", "good_args()['intensity'].astype(np.int16)"),
                 ("bool", "good_args()['intensity'] > 100"),
                 ("int8", "good_args()['intensity'].astype(np.int8)"),
                 ("object", "good_args()['intensity'].astype(object)"),
                 ("list", "good_args()['intensity'].tolist()"),
                 ("None", "None"), ("str", "'abc'"), ("bytes", "b'\\x00'*240000"),
                 ("1-D", "good_args()['intensity'].ravel()"),
                 ("3-D", "good_args()['intensity'][:, :, None]"),
                 ("0-d", "np.uint8(5)"),
                 ("(0,600)", "np.zeros((0,600), np.uint8)"),
                 ("(400,0)", "np.zeros((400,0), np.uint8)"),
                 ("(0,0)", "np.zeros((0,0), np.uint8)"),
                 ("non-contig rows ::2", "noncontig(good_args()['intensity'])"),
                 ("non-contig cols", "np.repeat(good_args()['intensity'],2,axis=1)[:, ::2]"),
                 ("Fortran order", "np.asfortranarray(good_args()['intensity'])"),
                 ("transposed view", "np.ascontiguousarray(good_args()['intensity'].T).T"),
                 ("reversed view", "good_args()['intensity'][::-1]"),
                 ("broadcast huge", "np.broadcast_to(np.uint8(1), (400, 10**9))"),
                 ("(70000,10) over limit", "np.zeros((70000,10), np.uint8)"),
                 ("(400,70000) over limit", "np.zeros((400,70000), np.uint8)"),
                 ]:
    extra = ""
    if nm in ("(0,600)", "(0,0)"): extra = ", azimuth_time_us=np.zeros(0, np.int64), azimuth_rad=np.zeros(0)"
    if nm == "(70000,10) over limit": extra = ", azimuth_time_us=np.arange(70000, dtype=np.int64), azimuth_rad=np.arange(70000)*2*np.pi/70000"
    C(G, "intensity " + nm, "R = mk(intensity=%s%s)" % (expr, extra), names=["intensity", "scan", "azimuth"])
C(G, "intensity read-only (valid)", "a=good_args()['intensity']; a.flags.writeable=False; R = mk(intensity=a)", "ok")
C(G, "intensity big-endian uint8 (same)", "R = mk(intensity=good_args()['intensity'].astype('>u1'))", "ok")
C(G, "intensity subclass matrix", "import warnings; warnings.simplefilter('ignore'); R = mk(intensity=np.asmatrix(good_args()['intensity']))", "any", names=["intensity"])
T = "good_args()['azimuth_time_us']"
for nm, expr in [("float64", T + ".astype(np.float64)"), ("int32", T + ".astype(np.int32)"),
                 ("uint64", T + ".astype(np.uint64)"), ("big-endian >i8", T + ".astype('>i8')"),
                 ("list", T + ".tolist()"), ("None", "None"), ("2-D", T + "[:, None]"),
                 ("short 399", T + "[:399]"), ("long 401", "np.arange(401, dtype=np.int64)"),
                 ("empty", "np.zeros(0, np.int64)"),
                 ("repeated", "with_val(%s, 5, %s[4])" % (T, T)),
                 ("decreasing", T + "[::-1].copy()"),
                 ("non-monotonic one", "with_val(%s, 200, 0)" % T),
                 ("all zero", "np.zeros(400, np.int64)"),
                 ("huge 2**62", T + " + 2**62"),
                 ("int64 min", "np.iinfo(np.int64).min + np.arange(400, dtype=np.int64)"),
                 ("int64 max wrap", "np.iinfo(np.int64).max - 399 + np.arange(400, dtype=np.int64)"),
                 ("span 2^53 (sweep 285 y)", "np.linspace(-2**52, 2**52, 400).astype(np.int64)"),
                 ("non-contig", "noncontig(%s)" % T),
                 ("seconds not us", "(np.arange(400)+1600000000).astype(np.int64)"),
                 ]:
    C(G, "azimuth_time_us " + nm, "R = mk(azimuth_time_us=%s)" % expr,
      "any" if nm in ("seconds not us",) else "err", names=["azimuth_time_us", "timestamp", "azimuth"])
A = "good_args()['azimuth_rad']"
for nm, expr in [("float32", A + ".astype(np.float32)"), ("int64", A + ".astype(np.int64)"),
                 ("big-endian >f8", A + ".astype('>f8')"), ("complex", A + ".astype(complex)"),
                 ("degrees", "np.degrees(%s)" % A), ("NaN one", "with_val(%s, 7, np.nan)" % A),
                 ("inf one", "with_val(%s, 7, np.inf)" % A), ("all NaN", "np.full(400, np.nan)"),
                 ("negative", A + " - 1"), ("shuffled", "np.random.default_rng(0).permutation(%s)" % A),
                 ("all zero", "np.zeros(400)"), ("one turn as [0,1)", A + "/(2*np.pi)"),
                 ("two turns", "np.linspace(0, 4*np.pi, 400, endpoint=False) % (2*np.pi)"),
                 ("half turn", A + "/2"), ("1e308", "np.full(400, 1e308)"),
                 ("counterclockwise decreasing", A + "[::-1].copy()"),
                 ("short", A + "[:10]"), ("non-contig", "noncontig(%s)" % A),
                 ("denormal", "np.full(400, 5e-324)")]:
    C(G, "azimuth_rad " + nm, "R = mk(azimuth_rad=%s)" % expr, names=["azimuth", "angle"])
for nm, v in [("0", "0.0"), ("-0.1", "-0.1"), ("NaN", "float('nan')"), ("inf", "float('inf')"),
              ("1e308", "1e308"), ("101", "101.0"), ("1e-320 denormal", "1e-320"), ("str", "'0.1'"),
              ("None", "None"), ("huge int 10**400", "10**400"), ("complex", "1j"), ("numpy nan", "np.float64('nan')")]:
    C(G, "range_resolution_m " + nm, "R = mk(range_resolution_m=%s)" % v,
      "any" if nm == "1e-320 denormal" else "err", names=["range_resolution", "resolution"])
for nm, v in [("NaN", "float('nan')"), ("inf", "float('inf')"), ("-inf", "-float('inf')"),
              ("1e308", "1e308"), ("-1001", "-1001.0"), ("str", "'x'")]:
    C(G, "range_offset_m " + nm, "R = mk(range_offset_m=%s)" % v, names=["range_offset", "offset"])
for nm, expr, ex in [("float", "np.ones(400)", "err"), ("bool", "np.ones(400, bool)", "err"),
                     ("short", "np.ones(399, np.uint8)", "err"), ("2-D", "np.ones((400,1), np.uint8)", "err"),
                     ("value 255", "np.full(400, 255, np.uint8)", "any"), ("value 7", "np.full(400, 7, np.uint8)", "any"),
                     ("all zero", "np.zeros(400, np.uint8)", "any"), ("non-contig", "noncontig(np.ones(400, np.uint8))", "err"),
                     ("list", "[1]*400", "err")]:
    C(G, "valid " + nm, "R = mk(valid=%s)" % expr, ex, names=["valid"])
for nm, v in [("CW", "'CW'"), ("empty", "''"), ("NUL", "'clockwise\\0'"), ("None", "None"), ("int", "1")]:
    C(G, "spin " + nm, "R = mk(spin=%s)" % v, names=["spin"])
for nm, v, ex in [("float 1.5", "1.5", "err"), ("str", "'1600000000000125'", "err"), ("2**70", "2**70", "err"),
                  ("-2**70", "-2**70", "err"), ("True", "True", "err"), ("np.uint64 max", "np.uint64(2**64-1)", "err"),
                  ("outside sweep", "0", "err"), ("np.int32", "np.int32(5)", "err"),
                  ("in sweep np.int64", "np.int64(1600000000000125)", "ok"), ("float whole", "1600000000000125.0", "err"),
                  ("NaN", "float('nan')", "err")]:
    C(G, "timestamp_us " + nm, "R = mk(timestamp_us=%s)" % v, ex, names=["timestamp"])
C(G, "name with NUL/newline", "R = mk(name='a\\0b\\nc'); R = repr(R)", "any")
C(G, "name 10 MB", "R = mk(name='x'*10_000_000); R = len(R.name)", "any")
C(G, "name bytes", "R = mk(name=b'abc')", "any", names=["name"])
C(G, "spin newline", "R = mk(spin='clock\\nwise')", names=["spin"])
C(G, "positional too few", "R = cfear.PolarScan(good_args()['intensity'])", names=["PolarScan", "argument"])
C(G, "1 azimuth scan", "R = mk(intensity=np.full((1,600),200,np.uint8), azimuth_time_us=np.array([5],np.int64), azimuth_rad=np.array([0.0]))", "any", names=["azimuth"])
C(G, "2 azimuths scan", "R = mk(intensity=np.full((2,600),200,np.uint8), azimuth_time_us=np.array([5,6],np.int64), azimuth_rad=np.array([0.0, np.pi]))", "any", names=["azimuth"])
C(G, "ranges_m of max scan", "s = mk(range_resolution_m=100.0, range_offset_m=1000.0); R = s.ranges_m", "ok")
C(G, "views outlive scan", "s = mk(); v = s.intensity; del s; import gc; gc.collect(); R = int(v.sum())", "ok")
C(G, "view write refused", "s = mk(); v = s.intensity; v[0,0]=1", names=["read-only", "writ"])

# ---------------------------------------------------------------- k_strongest_points
G = "k_strongest"
C(G, "baseline", "R = cfear.k_strongest_points(S())", "ok")
C(G, "real Oxford", "R = cfear.k_strongest_points(ox()[0])", "ok")
for nm, kw in [("k=0", "k=0"), ("k=-1", "k=-1"), ("k=4097", "k=4097"), ("k=2**31", "k=2**31"), ("k=10**30", "k=10**30"),
               ("k=1.5", "k=1.5"), ("k='12'", "k='12'"), ("k=None", "k=None"), ("k=True", "k=True"),
               ("z_min NaN", "z_min=float('nan')"), ("z_min inf", "z_min=float('inf')"), ("z_min -1", "z_min=-1.0"),
               ("z_min 256", "z_min=256.0"), ("z_min 1e308", "z_min=1e308"), ("z_min -inf", "z_min=-float('inf')"),
               ("min_distance NaN", "min_distance_m=float('nan')"), ("min_distance -1", "min_distance_m=-1.0"),
               ("min_distance inf", "min_distance_m=float('inf')"), ("min_distance 1e308", "min_distance_m=1e308"),
               ("min_distance str", "min_distance_m='2'")]:
    ex = "any" if nm in ("k=True",) else "err"
    key = kw.split("=")[0]
    C(G, nm, "R = cfear.k_strongest_points(S(), %s)" % kw, ex, names=[key])
C(G, "k=4096 on real", "R = cfear.k_strongest_points(ox()[0], k=4096)", "ok")
C(G, "min_distance beyond scan", "R = cfear.k_strongest_points(S(), min_distance_m=1000.0)", "ok")
for nm, v in [("None", "None"), ("str", "'scan'"), ("ndarray", "good_args()['intensity']"), ("Sequence", "ox()")]:
    C(G, "scan " + nm, "R = cfear.k_strongest_points(%s)" % v, names=["scan"])
C(G, "all-zero scan", "R = cfear.k_strongest_points(mk(intensity=np.zeros((400,600),np.uint8)))", "ok")

# ---------------------------------------------------------------- surface_features
G = "surface_features"
C(G, "baseline", "R = cfear.surface_features(P())", "ok")
for nm, expr, ex in [("None", "None", "err"), ("list", "P().tolist()", "err"), ("int64", "P().astype(np.int64)", "err"),
                     ("float16", "P().astype(np.float16)", "err"), ("1-D", "P().ravel()", "err"), ("(N,2)", "P()[:, :2].copy()", "err"),
                     ("(N,5)", "np.hstack([P(), P()[:, :1]])", "err"), ("3-D", "P()[None]", "err"),
                     ("empty (0,4)", "np.zeros((0,4), np.float32)", "ok"), ("empty (0,3)", "np.zeros((0,3))", "ok"),
                     ("non-contig", "noncontig(P())", "err"), ("Fortran", "np.asfortranarray(P())", "err"),
                     ("big-endian f8", "P().astype('>f8')", "any"),
                     ("x NaN all", "with_val(P(), (slice(None), 0), np.nan)", "any"),
                     ("x NaN one", "with_val(P(), (0, 0), np.nan)", "ok"),
                     ("x inf one", "with_val(P(), (0, 0), np.inf)", "ok"),
                     ("x 1e308 float64 (->inf f32)", "with_val(P().astype(np.float64), (0, 0), 1e308)", "ok"),
                     ("coords 1e30 all", "P()*np.array([1e30,1e30,1,1],np.float32)", "any"),
                     ("coords 3e38 all", "P()*np.array([3e37,3e37,1,1],np.float32)", "any"),
                     ("intensity NaN all", "with_val(P(), (slice(None), 2), np.nan)", "any"),
                     ("intensity inf one", "with_val(P(), (0, 2), np.inf)", "any"),
                     ("intensity -1e30", "with_val(P(), (slice(None), 2), -1e30)", "err"),
                     ("t NaN", "with_val(P(), (slice(None), 3), np.nan)", "ok"),
                     ("1 point", "P()[:1].copy()", "ok"),
                     ("all same point", "np.tile(np.array([[5,5,100,0]],np.float32),(1000,1))", "any"),
                     ("collinear points", "np.array([[i*0.01,0,100,0] for i in range(1000)],np.float32)", "any"),
                     ("2M points", "np.tile(P(), (400,1))", "any")]:
    C(G, "points " + nm, "R = cfear.surface_features(%s)" % expr, ex, names=["points", "intensity"])
for nm, kw, ex in [("grid 0", "grid_resolution_m=0.0", "err"), ("grid -1", "grid_resolution_m=-1.0", "err"),
                   ("grid NaN", "grid_resolution_m=float('nan')", "err"), ("grid inf", "grid_resolution_m=float('inf')", "err"),
                   ("grid 1e308", "grid_resolution_m=1e308", "any"), ("grid 1e-300", "grid_resolution_m=1e-300", "any"),
                   ("grid 1e-6", "grid_resolution_m=1e-6", "any"), ("grid 1e40 (f32 inf)", "grid_resolution_m=1e40", "any"),
                   ("minpts 0", "min_points_per_cell=0", "any"), ("minpts -5", "min_points_per_cell=-5", "any"),
                   ("minpts 2**31", "min_points_per_cell=2**31", "err"), ("minpts 1.5", "min_points_per_cell=1.5", "err"),
                   ("weighting str", "intensity_weighting='no'", "err"), ("weighting None", "intensity_weighting=None", "err"),
                   ("offset NaN", "intensity_offset=float('nan')", "err"), ("offset inf", "intensity_offset=float('inf')", "err"),
                   ("offset -inf", "intensity_offset=-float('inf')", "any"), ("offset -1e308", "intensity_offset=-1e308", "any"),
                   ("max_condition NaN", "max_condition=float('nan')", "err"), ("max_condition 0", "max_condition=0.0", "any"),
                   ("max_condition -1", "max_condition=-1.0", "any"), ("max_condition inf", "max_condition=float('inf')", "any"),
                   ("min_eigen NaN", "min_eigen_product=float('nan')", "err"), ("min_eigen -1", "min_eigen_product=-1.0", "any"),
                   ("min_eigen inf", "min_eigen_product=float('inf')", "any")]:
    key = kw.split("=")[0]
    C(G, nm, "R = cfear.surface_features(P(), %s)" % kw, ex, names=[key])

# ---------------------------------------------------------------- register_features
G = "register_features"
C(G, "baseline", "R = cfear.register_features(F(), F())", "ok")
for nm, src, ex in [("None", "None", "err"), ("list", "[F()]", "err"), ("empty dict", "{}", "err"),
                    ("no normals", "Fmod(normals=DEL)", "err"), ("means float32", "Fmod(means=F()['means'].astype(np.float32))", "err"),
                    ("means (M,3)", "Fmod(means=np.zeros((len(F()['means']),3)))", "err"),
                    ("means list", "Fmod(means=F()['means'].tolist())", "err"),
                    ("normals shorter", "Fmod(normals=F()['normals'][:-1].copy())", "err"),
                    ("cov (M,4)", "Fmod(covariances=F()['covariances'].reshape(-1,4).copy())", "err"),
                    ("means non-contig", "Fmod(means=noncontig(F()['means']))", "err"),
                    ("num_points int64", "Fmod(num_points=F()['num_points'].astype(np.int64))", "err"),
                    ("planarity short", "Fmod(planarity=F()['planarity'][:-1].copy())", "err"),
                    ("mean_intensity str", "Fmod(mean_intensity='x')", "err"),
                    ("empty features", "{k: v[:0].copy() for k, v in F().items()}", "any"),
                    ("means NaN all", "Fmod(means=np.full_like(F()['means'], np.nan))", "err"),
                    ("means NaN one", "Fmod(means=with_val(F()['means'], (0,0), np.nan))", "any"),
                    ("means inf one", "Fmod(means=with_val(F()['means'], (0,0), np.inf))", "any"),
                    ("means 1e308", "Fmod(means=F()['means']*1e306)", "any"),
                    ("normals zero", "Fmod(normals=np.zeros_like(F()['normals']))", "any"),
                    ("normals NaN", "Fmod(normals=np.full_like(F()['normals'], np.nan))", "err"),
                    ("normals not unit x1e6", "Fmod(normals=F()['normals']*1e6)", "any"),
                    ("cov NaN", "Fmod(covariances=np.full_like(F()['covariances'], np.nan))", "err"),
                    ("cov zero (singular)", "Fmod(covariances=np.zeros_like(F()['covariances']))", "any"),
                    ("cov negative-definite", "Fmod(covariances=-F()['covariances'])", "any"),
                    ("cov inf", "Fmod(covariances=np.full_like(F()['covariances'], np.inf))", "err"),
                    ("num_points negative", "Fmod(num_points=-F()['num_points'])", "any"),
                    ("planarity NaN", "Fmod(planarity=np.full_like(F()['planarity'], np.nan))", "any"),
                    ("mean_intensity NaN", "Fmod(mean_intensity=np.full_like(F()['mean_intensity'], np.nan))", "any")]:
    C(G, "source " + nm, "R = cfear.register_features(%s, F())" % src, ex, names=["source"])
C(G, "target empty features", "R = cfear.register_features(F(), {k: v[:0].copy() for k, v in F().items()})", "any", names=["target"])
C(G, "target NaN means", "R = cfear.register_features(F(), Fmod(means=np.full_like(F()['means'], np.nan)))", "err", names=["target"])
for nm, g, ex in [("NaN", "(float('nan'),0,0)", "err"), ("inf", "(float('inf'),0,0)", "err"), ("yaw inf", "(0,0,float('inf'))", "err"),
                  ("1e308", "(1e308,0,0)", "any"), ("yaw 1e18", "(0,0,1e18)", "any"), ("2 items", "(0,0)", "err"),
                  ("str", "'000'", "err"), ("None", "None", "err"), ("numpy array", "np.zeros(3)", "any"), ("far 1e6 m", "(1e6,0,0)", "any")]:
    C(G, "guess " + nm, "R = cfear.register_features(F(), F(), %s)" % g, ex, names=["guess"])
for nm, kw, ex in [("preset bogus", "preset='bogus'", "err"), ("preset ''", "preset=''", "err"), ("dataset bogus", "dataset='bogus'", "err"),
                   ("unknown key", "nosuchkey=1", "err"), ("cost bogus", "cost='bogus'", "err"), ("k=-1", "k=-1", "err"),
                   ("value None", "cost=None", "err"), ("value list", "cost=['p2l']", "err"), ("z_min nan", "z_min=float('nan')", "err"),
                   ("max_iterations huge", "max_iterations=10**12", "err"), ("key with =", "**{'k=1,z_min':'5'}", "err"),
                   ("value with comma", "cost='p2l,k=3'", "err"), ("value with newline", "cost='p2l\\nk=3'", "err"),
                   ("preset with NUL", "preset='cfear-1\\0'", "err")]:
    key = kw.split("=")[0].strip("*'{")
    C(G, nm, "R = cfear.register_features(F(), F(), %s)" % kw, ex, names=[key, "preset", "dataset", "key", "cost", "k", "z_min", "max_iterations"])

# ---------------------------------------------------------------- RadarOdometry
G = "RadarOdometry"
C(G, "baseline 3 real scans", "o = cfear.RadarOdometry(); [o.process(ox()[i]) for i in range(3)]; R = o.trajectory()", "ok")
for nm, code, ex in [
    ("preset bogus", "cfear.RadarOdometry('bogus')", "err"), ("preset None", "cfear.RadarOdometry(None)", "err"),
    ("preset ''", "cfear.RadarOdometry('')", "err"), ("preset newline", "cfear.RadarOdometry('cfear-1\\nx')", "err"),
    ("dataset bogus", "cfear.RadarOdometry(dataset='bogus')", "err"), ("dataset ''", "cfear.RadarOdometry(dataset='')", "err"),
    ("config missing", "cfear.RadarOdometry(config_file='/nonexistent/x.cfg')", "err"),
    ("config folder", "cfear.RadarOdometry(config_file=FX+'/cfg/folder.cfg')", "err"),
    ("config /dev/zero", "cfear.RadarOdometry(config_file='/dev/zero')", "err"),
    ("config /dev/null", "cfear.RadarOdometry(config_file='/dev/null')", "err"),
    ("config fifo", "cfear.RadarOdometry(config_file=FX+'/traj/fifo.txt')", "err"),
    ("config NUL path", "cfear.RadarOdometry(config_file=FX+'/cfg/good.cfg\\0junk')", "err"),
    ("config dangling link", "cfear.RadarOdometry(config_file=FX+'/traj/dangling.txt')", "err"),
    ("config link loop", "cfear.RadarOdometry(config_file=FX+'/traj/loop.txt')", "err"),
    ("config empty (valid)", "cfear.RadarOdometry(config_file=FX+'/cfg/empty.cfg')", "any"),
    ("config only comment", "cfear.RadarOdometry(config_file=FX+'/cfg/only_comment.cfg')", "any"),
    ("config bom", "cfear.RadarOdometry(config_file=FX+'/cfg/bom.cfg')", "any"),
    ("config crlf", "cfear.RadarOdometry(config_file=FX+'/cfg/crlf.cfg')", "any"),
    ("config garbage", "cfear.RadarOdometry(config_file=FX+'/cfg/garbage.bin')", "err"),
    ("config nul", "cfear.RadarOdometry(config_file=FX+'/cfg/nul.cfg')", "err"),
    ("config truncated", "cfear.RadarOdometry(config_file=FX+'/cfg/truncated.cfg')", "err"),
    ("config no value", "cfear.RadarOdometry(config_file=FX+'/cfg/no_value.cfg')", "err"),
    ("config no equals", "cfear.RadarOdometry(config_file=FX+'/cfg/no_equals.cfg')", "err"),
    ("config unknown key", "cfear.RadarOdometry(config_file=FX+'/cfg/unknown_key.cfg')", "err"),
    ("config dup key", "cfear.RadarOdometry(config_file=FX+'/cfg/dup_key.cfg')", "any"),
    ("config k nan", "cfear.RadarOdometry(config_file=FX+'/cfg/k_nan.cfg')", "err"),
    ("config k 12.5", "cfear.RadarOdometry(config_file=FX+'/cfg/k_float.cfg')", "err"),
    ("config k huge", "cfear.RadarOdometry(config_file=FX+'/cfg/k_huge.cfg')", "err"),
    ("config z_min nan", "cfear.RadarOdometry(config_file=FX+'/cfg/zmin_nan.cfg')", "err"),
    ("config z_min inf", "cfear.RadarOdometry(config_file=FX+'/cfg/zmin_inf.cfg')", "err"),
    ("config z_min -5", "cfear.RadarOdometry(config_file=FX+'/cfg/zmin_neg.cfg')", "err"),
    ("config grid 1e308", "cfear.RadarOdometry(config_file=FX+'/cfg/res_1e308.cfg')", "err"),
    ("config utf16", "cfear.RadarOdometry(config_file=FX+'/cfg/utf16.cfg')", "err"),
    ("config 2MB", "cfear.RadarOdometry(config_file=FX+'/cfg/huge_2MB.cfg')", "err"),
    ("config long value", "cfear.RadarOdometry(config_file=FX+'/cfg/long_value.cfg')", "err"),
    ("config [section]", "cfear.RadarOdometry(config_file=FX+'/cfg/section.cfg')", "err"),
    ("config yaml k: 12", "cfear.RadarOdometry(config_file=FX+'/cfg/yaml.cfg')", "err"),
    ("kw unknown", "cfear.RadarOdometry(nosuch=1)", "err"), ("kw k=0", "cfear.RadarOdometry(k=0)", "err"),
    ("kw k=1e9", "cfear.RadarOdometry(k=10**9)", "err"), ("kw k=1.5", "cfear.RadarOdometry(k=1.5)", "err"),
    ("kw k=True", "cfear.RadarOdometry(k=True)", "err"), ("kw k=None", "cfear.RadarOdometry(k=None)", "err"),
    ("kw k=[1]", "cfear.RadarOdometry(k=[1])", "err"), ("kw z_min nan", "cfear.RadarOdometry(z_min=float('nan'))", "err"),
    ("kw z_min inf", "cfear.RadarOdometry(z_min=float('inf'))", "err"), ("kw z_min 1e308", "cfear.RadarOdometry(z_min=1e308)", "err"),
    ("kw max_keyframes 0", "cfear.RadarOdometry(max_keyframes=0)", "err"), ("kw max_keyframes -1", "cfear.RadarOdometry(max_keyframes=-1)", "err"),
    ("kw max_keyframes 10**7", "cfear.RadarOdometry(max_keyframes=10**7)", "err"),
    ("kw cost bogus", "cfear.RadarOdometry(cost='bogus')", "err"), ("kw cost newline", "cfear.RadarOdometry(cost='p2l\\nk=1')", "err"),
    ("kw value with comma", "cfear.RadarOdometry(cost='p2l,k=1')", "err"), ("kw z_min '60 '", "cfear.RadarOdometry(z_min='60 ')", "any"),
    ("kw z_min hex", "cfear.RadarOdometry(z_min='0x3c')", "any"), ("kw z_min numpy float", "cfear.RadarOdometry(z_min=np.float64(60))", "any"),
    ("kw z_min numpy nan", "cfear.RadarOdometry(z_min=np.float64('nan'))", "err"),
    ("kw grid_resolution 1e-300", "cfear.RadarOdometry(grid_resolution_m=1e-300)", "err"),
    ]:
    C(G, nm, "R = " + code, ex, names=["preset", "dataset", "config", "cfg", "key", "k", "z_min", "max_keyframes", "cost", "grid", "/dev", "fx"])
C(G, "config keys exist", "R = cfear.config_keys()", "ok")
for nm, arg in [("None", "None"), ("str", "'scan'"), ("ndarray", "np.zeros((400,600),np.uint8)"), ("Sequence", "ox()")]:
    C(G, "process " + nm, "o = cfear.RadarOdometry(); R = o.process(%s)" % arg, names=["scan", "process"])
C(G, "process same scan twice", "o = cfear.RadarOdometry(); s = ox()[0]; o.process(s); R = o.process(s)", names=["timestamp", "increas", "scan"])
C(G, "process earlier scan after later", "o = cfear.RadarOdometry(); o.process(ox()[3]); R = o.process(ox()[1])", names=["timestamp", "increas", "scan"])
C(G, "process scan 1e6 s later", "o = cfear.RadarOdometry(); s=ox()[0]; o.process(s); g=s; R = o.process(cfear.PolarScan(np.ascontiguousarray(ox()[1].intensity), ox()[1].azimuth_time_us + 10**12, np.array(ox()[1].azimuth_rad), s.range_resolution_m))", "any")
C(G, "process overlapping sweeps (1 us later)", "o = cfear.RadarOdometry(); s=ox()[0]; o.process(s); R = o.process(cfear.PolarScan(np.array(s.intensity), s.azimuth_time_us + 1, np.array(s.azimuth_rad), s.range_resolution_m))", "any")
C(G, "process different bins/resolution", "o = cfear.RadarOdometry(); o.process(ox()[0]); s=mk(azimuth_time_us=ox()[1].azimuth_time_us.copy()); R = o.process(s)", "any")
C(G, "process all-zero scans", "o = cfear.RadarOdometry(); t=good_args()['azimuth_time_us']; [o.process(mk(intensity=np.zeros((400,600),np.uint8), azimuth_time_us=t+i*250000)) for i in range(3)]; R = o.trajectory()", "any")
C(G, "process all-255 scans", "o = cfear.RadarOdometry(); t=good_args()['azimuth_time_us']; [o.process(mk(intensity=np.full((400,600),255,np.uint8), azimuth_time_us=t+i*250000)) for i in range(3)]; R = o.trajectory()", "any")
C(G, "process 1-azimuth scans", "o = cfear.RadarOdometry(); R = [o.process(mk(intensity=np.full((1,600),200,np.uint8), azimuth_time_us=np.array([5+i*250000],np.int64), azimuth_rad=np.array([0.0]))) for i in range(3)]; R = o.trajectory()", "any")
C(G, "process denormal resolution", "o = cfear.RadarOdometry(); t=good_args()['azimuth_time_us']; [o.process(mk(range_resolution_m=1e-320, azimuth_time_us=t+i*250000)) for i in range(2)]; R = o.trajectory()", "any")
C(G, "process 285-year sweep", "o = cfear.RadarOdometry(); t=np.linspace(-2**52, 2**52, 400).astype(np.int64); o.process(mk(azimuth_time_us=t)); R = o.process(mk(azimuth_time_us=t + 2**52+10))", "any")
C(G, "process max range 100 m/bin", "o = cfear.RadarOdometry(); t=good_args()['azimuth_time_us']; [o.process(mk(range_resolution_m=100.0, range_offset_m=1000.0, azimuth_time_us=t+i*250000)) for i in range(3)]; R = o.trajectory()", "any")
C(G, "process counterclockwise", "o = cfear.RadarOdometry(); t=good_args()['azimuth_time_us']; [o.process(mk(spin='counterclockwise', azimuth_time_us=t+i*250000)) for i in range(3)]; R = o.trajectory()", "any")
C(G, "trajectory before process", "o = cfear.RadarOdometry(); R = o.trajectory()", "ok")
C(G, "last_scan_points before process", "o = cfear.RadarOdometry(); R = o.last_scan_points()", "any")
C(G, "last_scan_features before process", "o = cfear.RadarOdometry(); R = o.last_scan_features()", "any")
C(G, "after failed process, continue", "o = cfear.RadarOdometry(); s=ox()[0]; o.process(s)\ntry: o.process(s)\nexcept Exception: pass\nR = (o.process(ox()[1]), o.trajectory())", "ok")

# ---------------------------------------------------------------- kitti_drift / trajectory_errors / overall_drift
G = "metrics"
C(G, "kitti_drift baseline", "g=gt_long(); R = cfear.kitti_drift(g, g)", "ok")
C(G, "trajectory_errors baseline", "g=gt_long(); R = cfear.trajectory_errors(g, g)", "ok")
pose_bad = [("float32", "gt_long().astype(np.float32)", "err"), ("int64", "gt_long().astype(np.int64)", "err"),
            ("list", "gt_long().tolist()", "err"), ("None", "None", "err"), ("2-D", "gt_long().reshape(-1,4)", "err"),
            ("(N,4,3)", "gt_long()[:, :, :3].copy()", "err"), ("(N,2,4)", "gt_long()[:, :2].copy()", "err"),
            ("(N,3,4) valid", "gt_long()[:, :3].copy()", "ok"), ("empty (0,4,4)", "np.zeros((0,4,4))", "err"),
            ("1 pose", "gt_long()[:1].copy()", "err"), ("non-contig", "noncontig(gt_long())", "err"),
            ("big-endian", "gt_long().astype('>f8')", "err"),
            ("NaN one", "with_val(gt_long(), (10,0,3), np.nan)", "err"), ("inf one", "with_val(gt_long(), (10,0,3), np.inf)", "err"),
            ("1e308 one", "with_val(gt_long(), (10,0,3), 1e308)", "err"), ("all zero", "np.zeros_like(gt_long())", "err"),
            ("scaled rotation", "with_val(gt_long(), (10, slice(0,3), slice(0,3)), 2*np.eye(3))", "err"),
            ("bottom row junk", "with_val(gt_long(), (10, 3), np.array([1.,2,3,4]))", "err"),
            ("reflection", "with_val(gt_long(), (10, slice(0,3), slice(0,3)), np.diag([1.,1,-1]))", "err"),
            ("3e8 m far", "gt_long() + np.pad(np.full((800,1,1), 0.0), 0) + with_val(np.zeros((800,4,4)), (slice(None),0,3), 3e8)", "err")]
for nm, expr, ex in pose_bad:
    C(G, "kitti_drift estimate " + nm, "g=gt_long(); R = cfear.kitti_drift(g, %s)" % expr, ex, names=["estimate"])
    C(G, "trajectory_errors ground_truth " + nm, "g=gt_long(); R = cfear.trajectory_errors(%s, g if %r != '(N,3,4) valid' else g[:, :3].copy())" % (expr, nm), ex, names=["ground_truth"])
C(G, "kitti_drift N mismatch", "g=gt_long(); R = cfear.kitti_drift(g, g[:-1].copy())", names=["estimate", "ground_truth", "length", "poses"])
C(G, "trajectory_errors N mismatch", "g=gt_long(); R = cfear.trajectory_errors(g, g[:-1].copy())", names=["estimate", "ground_truth", "length", "poses"])
C(G, "trajectory_errors 2 poses", "g=gt_long(); R = cfear.trajectory_errors(g[:2].copy(), g[:2].copy())", "any")
C(G, "kitti_drift short path NaN (documented)", "g=gt_long()[:10].copy(); R = repr(cfear.kitti_drift(g, g))", "any")
for nm, kw, ex in [("step 0", "step=0", "err"), ("step -1", "step=-1", "err"), ("step 10**20", "step=10**20", "err"),
                   ("step 1.5", "step=1.5", "err"), ("step 10**6", "step=10**6", "any"),
                   ("lengths []", "lengths_m=[]", "err"), ("lengths [nan]", "lengths_m=[float('nan')]", "err"),
                   ("lengths [inf]", "lengths_m=[float('inf')]", "err"), ("lengths [-100]", "lengths_m=[-100.0]", "err"),
                   ("lengths [0]", "lengths_m=[0.0]", "err"), ("lengths [1e7]", "lengths_m=[1e7]", "err"),
                   ("lengths [1e-9]", "lengths_m=[1e-9]", "any"), ("lengths str", "lengths_m='100'", "err"),
                   ("lengths None", "lengths_m=None", "err"), ("lengths numpy", "lengths_m=np.array([100.0, 200.0])", "any"),
                   ("lengths 10^6 entries", "lengths_m=[100.0]*10**6", "any"),
                   ("lengths unsorted dup", "lengths_m=[800.0, 100.0, 100.0]", "any"), ("planar str", "planar='yes'", "err")]:
    C(G, "kitti_drift " + nm, "g=gt_long(); R = cfear.kitti_drift(g, g, %s)" % kw, ex, names=[kw.split("=")[0], "length"])
C(G, "overall_drift []", "R = repr(cfear.overall_drift([]))", "any", names=["sequences"])
C(G, "overall_drift [None]", "R = cfear.overall_drift([None])", names=["sequences"])
C(G, "overall_drift pooling bogus", "g=gt_long(); R = cfear.overall_drift([cfear.kitti_drift(g,g)], 'bogus')", names=["pooling"])
C(G, "overall_drift only NaN results", "g=gt_long()[:10].copy(); d=cfear.kitti_drift(g,g); R = repr(cfear.overall_drift([d, d]))", "any")
C(G, "overall_drift sequences pooling only NaN", "g=gt_long()[:10].copy(); d=cfear.kitti_drift(g,g); R = repr(cfear.overall_drift([d, d], 'sequences'))", "any")
C(G, "overall_drift of str", "R = cfear.overall_drift('abc')", names=["sequences"])

# ---------------------------------------------------------------- read_trajectory / write_trajectory
G = "read_trajectory"
C(G, "baseline kitti", "R = cfear.read_trajectory(FX+'/traj/good.txt')", "ok")
C(G, "baseline tum", "R = cfear.read_trajectory(FX+'/traj/tum_good.txt')", "ok")
C(G, "baseline boreas", "R = cfear.read_trajectory(FX+'/traj/boreas_good.txt')", "ok")
for f, ex in [("missing_nope.txt", "err"), ("a_folder.txt", "err"), ("empty.txt", "err"), ("whitespace.txt", "err"),
              ("truncated_mid_line.txt", "err"), ("truncated_mid_number.txt", "err"), ("garbage.bin", "err"), ("bom.txt", "ok"),
              ("crlf.txt", "ok"), ("cr_only.txt", "any"), ("nul_in_line.txt", "err"), ("nul_tail.txt", "err"), ("nan.txt", "err"),
              ("inf.txt", "err"), ("huge_1e308.txt", "err"), ("overflow_1e999.txt", "err"), ("11_numbers.txt", "err"),
              ("mixed_12_13.txt", "err"), ("word.txt", "err"), ("hex.txt", "any"), ("scaled_rotation.txt", "err"),
              ("all_zero.txt", "err"), ("long_line.txt", "err"), ("comment.txt", "any"), ("utf16.txt", "err"),
              ("tum_nonmono.txt", "err"), ("tum_reversed.txt", "err"), ("tum_dup.txt", "err"), ("tum_quat_zero.txt", "err"),
              ("tum_quat_nan.txt", "err"), ("tum_time_nan.txt", "err"), ("tum_time_huge.txt", "err"), ("boreas_nonmono.txt", "err"),
              ("boreas_time_float.txt", "err"), ("boreas_time_huge.txt", "err"), ("boreas_time_neg.txt", "any"),
              ("dangling.txt", "err"), ("loop.txt", "err"), ("fifo.txt", "err"), ("noperm.txt", "any")]:
    C(G, f, "R = cfear.read_trajectory(FX+'/traj/%s')" % f, ex, names=[f])
for nm, p in [("/dev/zero", "'/dev/zero'"), ("/dev/null", "'/dev/null'"), ("/dev/urandom", "'/dev/urandom'"), ("/proc/self/mem", "'/proc/self/mem'"),
              ("/proc/self/status", "'/proc/self/status'"), ("NUL in path", "FX+'/traj/good.txt\\0x'"), ("empty path", "''"),
              ("newline in path", "FX+'/traj/no\\nsuch'"), ("None", "None"), ("bytes path", "(FX+'/traj/good.txt').encode()"),
              ("pathlib", "__import__('pathlib').Path(FX+'/traj/good.txt')"), ("4096-char path", "'/tmp/'+'a'*5000")]:
    C(G, "path " + nm, "R = cfear.read_trajectory(%s)" % p, "any" if nm in ("bytes path", "pathlib") else "err",
      names=["/dev", "/proc", "path", "good.txt", "no", "aaaa", "''", "file", "\\0", "\\n"])
for nm, fm, ex in [("bogus", "'bogus'", "err"), ("tum on kitti", "'tum'", "err"), ("boreas on kitti", "'boreas'", "err"), ("None", "None", "err"), ("KITTI upper", "'KITTI'", "any")]:
    C(G, "format " + nm, "R = cfear.read_trajectory(FX+'/traj/good.txt', %s)" % fm, ex, names=["format", "good.txt", "kitti", "bogus"])
C(G, "kitti format on tum file", "R = cfear.read_trajectory(FX+'/traj/tum_good.txt', 'kitti')", "err", names=["tum_good"])

G = "write_trajectory"
W = "import tempfile, os; D = tempfile.mkdtemp(dir='/tmp/attack/fx'); g = gt_long()[:20].copy(); ts = np.arange(20, dtype=np.int64)*250000 + 1600000000000000\n"
def after_fail(expect_missing):  # verify nothing half-written left
    return "\nleft = os.listdir(D); assert not left, 'left in output folder: %s' % left"
C(G, "baseline kitti", W + "cfear.write_trajectory(D+'/t.txt', ts, g); R = cfear.read_trajectory(D+'/t.txt')", "ok")
C(G, "baseline tum roundtrip", W + "cfear.write_trajectory(D+'/t.txt', ts, g, 'tum'); R = cfear.read_trajectory(D+'/t.txt')[0].tolist() == ts.tolist()", "ok")
C(G, "baseline boreas", W + "cfear.write_trajectory(D+'/t.txt', ts, g, 'boreas'); R = cfear.read_trajectory(D+'/t.txt')", "ok")
for nm, call, ex in [
    ("path is folder", "cfear.write_trajectory(D, ts, g)", "err"),
    ("parent missing", "cfear.write_trajectory(D+'/no/such/t.txt', ts, g)", "err"),
    ("path NUL", "cfear.write_trajectory(D+'/t.txt\\0x', ts, g)", "err"),
    ("path empty", "cfear.write_trajectory('', ts, g)", "err"),
    ("path /dev/null", "cfear.write_trajectory('/dev/null', ts, g)", "err"),
    ("path /dev/full", "cfear.write_trajectory('/dev/full', ts, g)", "err"),
    ("path /proc/version", "cfear.write_trajectory('/proc/version', ts, g)", "err"),
    ("path unwritable dir /proc", "cfear.write_trajectory('/proc/t.txt', ts, g)", "err"),
    ("path trailing slash", "cfear.write_trajectory(D+'/t.txt/', ts, g)", "err"),
    ("path over link", "os.symlink('/tmp/attack/fx/victim', D+'/l.txt'); cfear.write_trajectory(D+'/l.txt', ts, g)", "err"),
    ("path fifo", "os.mkfifo(D+'/f.txt'); cfear.write_trajectory(D+'/f.txt', ts, g)", "err"),
    ("ts float", "cfear.write_trajectory(D+'/t.txt', ts.astype(float), g)", "err"),
    ("ts short", "cfear.write_trajectory(D+'/t.txt', ts[:-1].copy(), g)", "err"),
    ("ts list", "cfear.write_trajectory(D+'/t.txt', ts.tolist(), g)", "err"),
    ("ts non-monotonic tum", "cfear.write_trajectory(D+'/t.txt', ts[::-1].copy(), g, 'tum')", "err"),
    ("ts duplicate boreas", "cfear.write_trajectory(D+'/t.txt', np.zeros(20, np.int64), g, 'boreas')", "err"),
    ("ts None tum", "cfear.write_trajectory(D+'/t.txt', None, g, 'tum')", "err"),
    ("ts int64 max tum", "cfear.write_trajectory(D+'/t.txt', np.iinfo(np.int64).max - 20 + np.arange(20, dtype=np.int64), g, 'tum')", "err"),
    ("ts negative tum", "cfear.write_trajectory(D+'/t.txt', -10**6 + np.arange(20, dtype=np.int64), g, 'tum')", "any"),
    ("poses NaN", "cfear.write_trajectory(D+'/t.txt', ts, with_val(g, (3,0,3), np.nan))", "err"),
    ("poses inf", "cfear.write_trajectory(D+'/t.txt', ts, with_val(g, (3,0,3), np.inf))", "err"),
    ("poses 1e308", "cfear.write_trajectory(D+'/t.txt', ts, with_val(g, (3,0,3), 1e308))", "err"),
    ("poses scaled", "cfear.write_trajectory(D+'/t.txt', ts, with_val(g, (3, slice(0,3), slice(0,3)), 5*np.eye(3)))", "err"),
    ("poses bottom row junk", "cfear.write_trajectory(D+'/t.txt', ts, with_val(g, (3, 3), np.array([1.,1,1,1])))", "err"),
    ("poses empty", "cfear.write_trajectory(D+'/t.txt', np.zeros(0, np.int64), np.zeros((0,4,4)))", "err"),
    ("poses float32", "cfear.write_trajectory(D+'/t.txt', ts, g.astype(np.float32))", "err"),
    ("poses (N,3,4) kitti", "cfear.write_trajectory(D+'/t.txt', ts, g[:, :3].copy())", "ok"),
    ("format bogus", "cfear.write_trajectory(D+'/t.txt', ts, g, 'bogus')", "err"),
    ("format None", "cfear.write_trajectory(D+'/t.txt', ts, g, None)", "err"),
    ]:
    if ex == "err":
        code = W + "try:\n    " + call.replace("; ", "\n    ") + "\nexcept Exception as e:\n    left = [f for f in os.listdir(D) if f not in ('l.txt', 'f.txt')]\n    assert not left, 'after %r, left in output folder: %s' % (e, left)\n    raise\nR = os.listdir(D)"
    else:
        code = W + call + "; R = cfear.read_trajectory(D+'/t.txt')"
    C(G, nm, code, ex, names=["path", "t.txt", "/dev", "/proc", "poses", "timestamp", "format", "l.txt", "f.txt", "attack/fx"] + (["cannot write"] if nm == "path empty" else []))

# ---------------------------------------------------------------- open_dataset / Sequence
G = "open_dataset"
C(G, "baseline", "s = cfear.open_dataset(OX); R = (len(s), s.ground_truth, s[0], s[-1])", "ok")
for nm, p in [("missing", "'/nonexistent/x'"), ("a file", "OX+'/radar.timestamps'"), ("/dev/zero", "'/dev/zero'"), ("empty folder", "FX+'/ds/empty_folder'"),
              ("NUL path", "OX+'\\0x'"), ("empty path", "''"), ("None", "None"), ("root /", "'/'"), ("newline path", "'/tmp/a\\nb'"),
              ("radar subfolder", "OX+'/radar'"), ("/proc", "'/proc'")]:
    C(G, "path " + nm, "R = cfear.open_dataset(%s)" % p, "err", names=["/", "path", "folder", "radar"])
for nm, kw, ex in [("dataset bogus", "dataset='bogus'", "err"), ("dataset boreas on oxford", "dataset='boreas'", "err"),
                   ("dataset mulran on oxford", "dataset='mulran'", "err"), ("dataset radiate on oxford", "dataset='radiate'", "err"),
                   ("resolution nan", "range_resolution_m=float('nan')", "err"), ("resolution -1", "range_resolution_m=-1.0", "err"),
                   ("resolution inf", "range_resolution_m=float('inf')", "err"), ("resolution 1e308", "range_resolution_m=1e308", "err"),
                   ("resolution 1e-320", "range_resolution_m=1e-320", "any"), ("load_gt str", "load_ground_truth='no'", "err")]:
    C(G, nm, "s = cfear.open_dataset(OX, %s); R = (len(s), s[0])" % kw, ex, names=["dataset", "resolution", "oxford_tiny", "load_ground_truth"])
for d, ex in [("trunc_png", "err"), ("empty_png", "err"), ("garbage_png", "err"), ("header_only_png", "err"), ("flip_bytes_png", "err"),
              ("png_is_folder", "err"), ("ts_garbage", "err"), ("ts_empty", "err"), ("ts_crlf", "any"), ("ts_bom", "any"),
              ("ts_nonmono", "any"), ("gt_trunc", "err"), ("gt_empty", "err"), ("gt_header_only", "err"), ("gt_nan", "err"),
              ("gt_garbage", "err"), ("gt_crlf_bom", "any"), ("gt_folder", "err"), ("no_scans", "err"), ("png_renamed_nonnum", "err"),
              ("png_swapped_names", "err"), ("png_duplicate", "err")]:
    C(G, "hostile " + d, "s = cfear.open_dataset(FX+'/ds/%s'); R = (len(s), s.ground_truth, [s[i].timestamp_us for i in range(len(s))])" % d, ex,
      names=[d, ".png", "radar.timestamps", "radar_odometry.csv"])
C(G, "gt_nan without gt", "s = cfear.open_dataset(FX+'/ds/gt_nan', load_ground_truth=False); R = (len(s), s[0])", "ok")
for nm, i in [("index 11", "11"), ("index -12", "-12"), ("index 10**30", "10**30"), ("index 'a'", "'a'"), ("index 1.0", "1.0"), ("index None", "None"), ("slice", "slice(0,2)")]:
    C(G, "Sequence " + nm, "s = cfear.open_dataset(OX); R = s[%s]" % i, names=["-12"] if nm == "index -12" else ["index", "scan"])
C(G, "Sequence iterate after folder deleted", "import shutil; shutil.copytree(OX, FX+'/ds_tmp_del', dirs_exist_ok=True); s = cfear.open_dataset(FX+'/ds_tmp_del'); shutil.rmtree(FX+'/ds_tmp_del'); R = s[0]", "err", names=["ds_tmp_del"])
C(G, "mulran csv file as folder", "R = cfear.open_dataset('/work/shared/data/mulran_scan')", "any", names=["mulran_scan"])
C(G, "boreas_rt_frame folder", "s = cfear.open_dataset('/work/shared/data/boreas_rt_frame'); R = (len(s), s[0])", "any", names=["boreas_rt_frame"])
C(G, "radiate folder", "s = cfear.open_dataset('/work/shared/data/radiate_tiny_foggy'); R = (len(s), s[0])", "ok")

# ---------------------------------------------------------------- simulate
G = "simulate"
C(G, "baseline", "s = cfear.simulate('urban', 100.0, max_scans=2); R = (len(s), s[0], s.ground_truth)", "ok")
for nm, args, ex in [("scene bogus", "'bogus'", "err"), ("scene ''", "''", "err"), ("scene None", "None", "err"), ("scene NUL", "'urban\\0'", "err"),
                     ("length 0", "'urban', 0.0", "err"), ("length -1", "'urban', -1.0", "err"), ("length nan", "'urban', float('nan')", "err"),
                     ("length inf", "'urban', float('inf')", "err"), ("length 1e308", "'urban', 1e308", "err"), ("length 1e9", "'urban', 1e9", "err"),
                     ("length 1e-300", "'urban', 1e-300", "any"), ("length str", "'urban', '100'", "err"),
                     ("seed -1", "'urban', 100.0, -1", "err"), ("seed 2**32", "'urban', 100.0, 2**32", "err"), ("seed 1.5", "'urban', 100.0, 1.5", "err"),
                     ("sensor bogus", "'urban', 100.0, sensor='bogus'", "err"), ("sensor ''", "'urban', 100.0, sensor=''", "err"),
                     ("max_scans -1", "'urban', 100.0, max_scans=-1", "err"), ("max_scans 2**64", "'urban', 100.0, max_scans=2**64", "err"),
                     ("max_scans huge ok", "'urban', 100.0, max_scans=2**63", "any")]:
    C(G, nm, "s = cfear.simulate(%s); R = (len(s), s[0])" % args, ex, names=["scene", "length", "seed", "sensor", "max_scans"])
for scene in ["suburban", "highway", "forest", "corridor", "motorway"]:
    C(G, "scene %s 1e-3 m" % scene, "s = cfear.simulate('%s', 1e-3); R = (len(s), s[0], s.ground_truth)" % scene, "any", names=["length"])
C(G, "sensor boreas-rt", "s = cfear.simulate('urban', 50.0, sensor='boreas-rt'); R = (len(s), s[0])", "ok")
C(G, "sensor mulran", "s = cfear.simulate('urban', 50.0, sensor='mulran'); R = (len(s), s[0])", "ok")

C("write_trajectory", "boreas negative stamps (reader refuses them)", W + "cfear.write_trajectory(D+'/t.txt', -10**6 + np.arange(20, dtype=np.int64), g, 'boreas'); R = os.listdir(D)", "err", names=["t.txt", "timestamp"])
C("write_trajectory", "kitti 1e7 m poses round trip", W + "cfear.write_trajectory(D+'/t.txt', ts, with_val(g, (slice(None),0,3), 5e7)); R = cfear.read_trajectory(D+'/t.txt')", "any", names=["t.txt"])
C("metrics", "kitti_drift lengths 10^4 entries", "g=gt_long(); import time; t=time.time(); cfear.kitti_drift(g, g, lengths_m=[100.0]*10**4); R = round(time.time()-t, 1)", "any")

# ---------------------------------------------------------------- extra: sizes at the limits, odd combinations
C("PolarScan", "1 x 65536 bins, k=4096", "s = mk(intensity=np.full((400, 65536), 200, np.uint8)); R = cfear.k_strongest_points(s, k=4096).shape", "any")
C("RadarOdometry", "process 65536 azimuths x 4 bins", "A=65536; o=cfear.RadarOdometry(); t=np.arange(A, dtype=np.int64)*4+10**15; ang=(np.arange(A)+0.5)*2*np.pi/A\nfor i in range(2): o.process(cfear.PolarScan(np.full((A,4),200,np.uint8), t+i*300000, ang, 1.0))\nR = o.trajectory()", "any")
C("RadarOdometry", "kw empty key", "R = cfear.RadarOdometry(**{'': 1})", "err", names=["parameter", "''"])
C("RadarOdometry", "dataset auto", "R = cfear.RadarOdometry(dataset='auto')", "any", names=["dataset"])
C("RadarOdometry", "config path newline", "R = cfear.RadarOdometry(config_file=FX+'/cfg/no\\nsuch.cfg')", "err", names=["no\\nsuch", "cfg"])
C("RadarOdometry", "config bytes path", "R = cfear.RadarOdometry(config_file=(FX+'/cfg/good.cfg').encode())", "any", names=["cfg"])
C("register_features", "1M features each", "n=10**6; f={'means': np.random.default_rng(0).uniform(-100,100,(n,2)), 'normals': np.tile([[1.0,0.0]],(n,1)), 'covariances': np.tile(np.eye(2)*0.1,(n,1,1))}; import time; t=time.time(); cfear.register_features(f, f); R = round(time.time()-t,1)", "any")
C("surface_features", "2M random points grid 0.05", "p=np.random.default_rng(0).uniform(-200,200,(2*10**6,4)).astype(np.float32); p[:,2]=100; R = cfear.surface_features(p, grid_resolution_m=0.05)['means'].shape", "any")
C("open_dataset", "mulran ray csv dataset", "s = cfear.open_dataset('/work/shared/data/mulran_scan'); R = (len(s), s[0])", "any", names=["mulran"])
C("metrics", "kitti_drift 3M poses", "n=3*10**6; g=np.tile(np.eye(4),(n,1,1)); g[:,0,3]=np.arange(n)*0.01; import time; t=time.time(); d=cfear.kitti_drift(g,g); R=(round(time.time()-t,1), repr(d))", "any")
C("write_trajectory", "3M poses tum (reader limit 2M)", W + "n=3*10**6; G=np.tile(np.eye(4),(n,1,1)); G[:,0,3]=np.arange(n)*0.01; T=np.arange(n,dtype=np.int64)*250000+10**15; cfear.write_trajectory(D+'/big.tum', T, G, 'tum'); R = os.listdir(D)", "err", names=["big.tum", "poses"])
