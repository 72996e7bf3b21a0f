#!/usr/bin/env python3
"""Issue 13 measurements on folders that tools/measure-localize.py wrote (not
part of ctest): re-run them with another build, the maps and pieces kept.

  measure-relocalize.py kidnap BUILD ROOT [CFG]
      the kidnapped cold starts (kid*.clf) of every ROOT/<log>_s<seed>:
      fixed / fixed within 5 s / wrong (> 0.5 m or 5 deg), over all starts
      and over the on-map ones (the truth within 1 m of the first half's
      path for at least 80% of the piece's first 5 s: the others start
      where the map has not been).
  measure-relocalize.py seeds BUILD ROOT [CFG]
      the second half of every ROOT/<log>_s1 localized with seeds 1-5,
      without and with --initial-pose: posed share, cross-relation
      error and real-time factor (data time / wall time), mean and worst,
      and the CPU seconds of all five runs (steadier than wall time on a
      shared machine).

The truth of a kidnapped start is the --initial-pose localization of
measure-localize.py (loc_pose) where it has a pose, else the whole-log run,
as in measure-localize.py. That run can itself slide along a bare corridor:
a wrong fix that the whole-log run agrees with (within 0.5 m and 5 deg) is
still counted wrong, and also reported apart.
CFG: default config/gbaram-slam-loops.ini."""
import bisect, glob, json, math, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

if len(sys.argv) < 4 or sys.argv[1] not in ("kidnap", "seeds"):
    sys.exit(__doc__)
mode, build, root = sys.argv[1], sys.argv[2], sys.argv[3]
here = os.path.dirname(os.path.abspath(__file__))
cfg = sys.argv[4] if len(sys.argv) > 4 else os.path.join(here, "..", "config", "gbaram-slam-loops.ini")
app = lambda p: os.path.join(build, "apps", p)
out_root = root.rstrip("/") + "_" + mode + "_" + os.path.basename(os.path.abspath(build))


def traj(p):
    r = []
    for line in open(p):
        f = line.split()
        if f and not f[0].startswith("#"):
            r.append((float(f[0]), float(f[1]), float(f[2]), float(f[3])))
    return r


def localize(out, mapdir, data, seed, extra=()):
    os.makedirs(out, exist_ok=True)
    p = subprocess.Popen([app("gbaram-localize"), "--quiet", "--seed", seed, *extra, "--out", out, cfg, mapdir, data],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    js = json.load(open(f"{out}/localization.json"))
    js["cpu_s"] = usage.ru_utime + usage.ru_stime
    return js


def kidnap():
    jobs = []
    for d in sorted(glob.glob(f"{root}/*_s*")):
        key = os.path.basename(d)
        for k in range(len(glob.glob(f"{d}/kid*.clf"))):
            jobs.append((d, key, k))

    def one(j):
        d, key, k = j
        out = f"{out_root}/{key}/kid{k}"
        return j, localize(out, f"{d}/map", f"{d}/kid{k}.clf", key.split("_s")[-1]), traj(f"{out}/trajectory.txt")

    with ThreadPoolExecutor(2) as ex:
        results = list(ex.map(one, jobs))
    cache = {}
    tot = {"all": [0] * 5, "on-map": [0] * 5}  # starts, fixed, within 5 s, wrong, disputed
    for (d, key, k), js, tr in results:
        if d not in cache:
            full, lp, mp = traj(f"{d}/full/trajectory.txt"), traj(f"{d}/loc_pose/trajectory.txt"), traj(f"{d}/map/trajectory.txt")
            cache[d] = (full, [p[0] for p in full], lp, [p[0] for p in lp], mp[::3])
        full, ft, lp, lpt, path = cache[d]

        def truth(t):
            i = bisect.bisect_left(lpt, t)
            for q in (i - 1, i):
                if 0 <= q < len(lp) and abs(lp[q][0] - t) < 0.15:
                    return lp[q]
            return full[min(bisect.bisect_left(ft, t), len(ft) - 1)]

        ts = [float(x.split()[-3]) for x in open(f"{d}/kid{k}.clf") if x.startswith(("ROBOTLASER1", "FLASER"))]
        first = [truth(t) for t in ts if t - ts[0] <= 5]
        near = sum(1 for g in first if min(math.hypot(g[1] - p[1], g[2] - p[2]) for p in path) < 1.0)
        groups = ["all"] + (["on-map"] if near >= 0.8 * len(first) else [])
        for g in groups:
            tot[g][0] += 1
        if not tr:
            continue
        t, x, y, th = tr[0]
        g = truth(t)
        off = lambda r: math.hypot(x - r[1], y - r[2]) > 0.5 or abs(math.degrees(math.remainder(th - r[3], 2 * math.pi))) > 5
        wrong = off(g)
        # The truth is itself an estimate: where the whole-log run agrees
        # with the fix and not with the --initial-pose run, one of the two
        # references slid (e.g. along a bare corridor); such a fix is
        # counted wrong but also reported apart.
        disputed = wrong and not off(full[min(bisect.bisect_left(ft, t), len(ft) - 1)])
        for grp in groups:
            tot[grp][1] += 1
            tot[grp][2] += js["first_fix_s"] is not None and js["first_fix_s"] <= 5.0
            tot[grp][3] += wrong
            tot[grp][4] += disputed
        if wrong:
            print(f"wrong fix: {key} kid{k} after {js['first_fix_s']:.1f} s" +
                  (" (the whole-log run agrees with it)" if disputed else ""))
    for g, (n, fixed, ok5, wrong, disputed) in tot.items():
        print(f"{g}: {n} starts, {fixed} fixed, {ok5} within 5 s, {wrong} wrong"
              f" ({disputed} of them where the whole-log run agrees with the fix)")


def seeds():
    jobs = [(d, s, m) for d in sorted(glob.glob(f"{root}/*_s1")) for s in "12345" for m in ("no pose", "pose")]

    def one(j):
        d, s, m = j
        out = f"{out_root}/{os.path.basename(d)}_{s}_{m.replace(' ', '')}"
        extra = []
        if m == "pose":
            last = traj(f"{d}/map/trajectory.txt")[-1]
            extra = [f"--initial-pose={last[1]},{last[2]},{math.degrees(last[3])}"]
        js = localize(out, f"{d}/map", f"{d}/second.clf", s, extra)
        with open(f"{out}/merged.txt", "w") as f:
            for p in (f"{d}/map/trajectory.txt", f"{out}/trajectory.txt"):
                for line in open(p):
                    if line.strip() and not line.startswith("#"):
                        f.write(" ".join(line.split()[:4]) + "\n")
        r = subprocess.run([app("gbaram-eval"), f"{out}/merged.txt", f"{d}/cross.relations"],
                           capture_output=True, text=True).stdout
        return j, (100.0 * js["localized_scans"] / max(1, js["scans"]), float(r.split("trans ")[1].split()[0]),
                   js["realtime_factor"], js["cpu_s"])

    with ThreadPoolExecutor(2) as ex:
        results = list(ex.map(one, jobs))
    rows = {}
    for (d, s, m), v in results:
        rows.setdefault((os.path.basename(d).split("_s")[0], m), []).append(v)
    print("| log | initial pose | posed mean / worst | cross error mean / worst (m) | real-time factor mean / worst | CPU s | per seed 1-5 (posed, error) |")
    print("|---|---|---|---|---|---|---|")
    for (log, m), v in sorted(rows.items()):
        print(f"| {log} | {m} | {sum(x[0] for x in v) / len(v):.1f}% / {min(x[0] for x in v):.1f}% | "
              f"{sum(x[1] for x in v) / len(v):.3f} / {max(x[1] for x in v):.3f} | "
              f"{sum(x[2] for x in v) / len(v):.0f} / {min(x[2] for x in v):.0f} | {sum(x[3] for x in v):.1f} | "
              + " ".join(f"{x[0]:.0f}% {x[1]:.3f}" for x in v) + " |")


kidnap() if mode == "kidnap" else seeds()
