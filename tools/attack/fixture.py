# Shared fixture for every Python attack case (exec'd in each subprocess).
import numpy as np, cfear, math, os, sys, functools
FX = "/tmp/attack/fx"
OX = "/work/shared/data/oxford_tiny"

@functools.lru_cache(None)
def sim_scan():
    return cfear.simulate("urban", 100.0, max_scans=3)[0]

@functools.lru_cache(None)
def ox():
    return cfear.open_dataset(OX)

def good_args():
    """Arrays of a small valid synthetic scan: 400 azimuths x 600 bins."""
    A, B = 400, 600
    rng = np.random.default_rng(1)
    inten = rng.integers(0, 40, (A, B), dtype=np.uint8)
    for a in range(A):            # a square room: strong walls
        th = 2*np.pi*a/A
        r = 20.0/max(abs(math.cos(th)), abs(math.sin(th)))
        b = int(r/0.1)
        if b < B: inten[a, b:b+3] = 200
    t = 1_600_000_000_000_000 + np.arange(A, dtype=np.int64)*625
    ang = (np.arange(A, dtype=np.float64)+0.5)*2*np.pi/A
    return dict(intensity=inten, azimuth_time_us=t, azimuth_rad=ang, range_resolution_m=0.1)

def mk(**over):
    a = good_args(); a.update(over)
    pos = [a.pop(k) for k in ("intensity", "azimuth_time_us", "azimuth_rad", "range_resolution_m")]
    return cfear.PolarScan(*pos, **a)

@functools.lru_cache(None)
def S():  return mk()
@functools.lru_cache(None)
def P():  return cfear.k_strongest_points(S())
@functools.lru_cache(None)
def F():  return cfear.surface_features(P())

def Fmod(**over):
    f = {k: v.copy() for k, v in F().items()}
    for k, v in over.items():
        if v is DEL: f.pop(k, None)
        else: f[k] = v
    return f
DEL = object()

def gt_long():
    # a 2 km straight-and-curving path, (N,4,4)
    n = 800; th = np.linspace(0, 3, n); P_ = np.zeros((n, 4, 4))
    x = np.cumsum(np.cos(th))*2.5; y = np.cumsum(np.sin(th))*2.5
    for i in range(n):
        c, s = math.cos(th[i]), math.sin(th[i])
        P_[i] = [[c, -s, 0, x[i]], [s, c, 0, y[i]], [0, 0, 1, 0], [0, 0, 0, 1]]
    return P_

def with_val(a, idx, v):
    a = a.copy(); a[idx] = v; return a

def noncontig(a):
    big = np.repeat(a, 2, axis=0); return big[::2]
