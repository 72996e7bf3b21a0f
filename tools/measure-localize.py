#!/usr/bin/env python3
"""Issue 13 measurements (not part of ctest): split a Radish log in two halves in time, map the
first, localize the second (with and without --initial-pose), continue, and
kidnapped cold starts. Usage: measure.py BUILD LOG [N_KIDNAP] [SEED]
Environment: OUT (folder), CFG (config), TAG (folder suffix), SKIP_CONTINUE=1."""
import gzip, json, math, os, random, subprocess, sys, bisect
build, log = sys.argv[1], sys.argv[2]
nk = int(sys.argv[3]) if len(sys.argv) > 3 else 10
seed = sys.argv[4] if len(sys.argv) > 4 else "1"
name = os.path.basename(log).split('.')[0]
root = os.environ.get("OUT", "/tmp/gbaram_measure_localize") + f"/{name}_s{seed}" + os.environ.get("TAG", "")
os.makedirs(root, exist_ok=True)
cfg = os.environ.get("CFG", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "gbaram-slam.ini"))
rel = log.replace('.clf.gz', '.relations')
lines = gzip.open(log, 'rt').read().splitlines()
def ts(l):
    f = l.split()
    if not f or f[0] not in ('ODOM', 'ROBOTLASER1', 'FLASER'): return None
    return float(f[-3])
lt = [ts(l) for l in lines if l.startswith(('ROBOTLASER1', 'FLASER'))]
tmid = 0.5 * (min(lt) + max(lt))
def write(path, lo, hi):
    with open(path, 'w') as f:
        for l in lines:
            t = ts(l)
            if t is None or lo <= t < hi: f.write(l + '\n')
first, second = f"{root}/first.clf", f"{root}/second.clf"
write(first, -1e18, tmid); write(second, tmid, 1e18)
def run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0: print("FAIL", args, r.stderr.strip()[-300:])
    return r
B = lambda p: os.path.join(build, 'apps', p)
def slam(out, data, extra=()):
    if not os.path.exists(f"{out}/summary.json"):
        run([B('gbaram-slam'), '--quiet', '--seed', seed, *extra, '--out', out, cfg, data])
slam(f"{root}/map", first); slam(f"{root}/full", log)
def traj(p):
    r = []
    for l in open(p):
        f = l.split()
        if f and not f[0].startswith('#'): r.append((float(f[0]), float(f[1]), float(f[2]), float(f[3])))
    return r
full = traj(f"{root}/full/trajectory.txt")
# Cross relations.
cross = f"{root}/cross.relations"
with open(cross, 'w') as f:
    for l in open(rel):
        x = l.split()
        if len(x) >= 8 and float(x[0]) < tmid <= float(x[1]) or len(x) >= 8 and float(x[1]) < tmid <= float(x[0]):
            f.write(l)
ncross = sum(1 for _ in open(cross))
def evalr(tr):
    r = run([B('gbaram-eval'), tr, cross]); return r.stdout.strip().replace('\n', ' | ')
def merged(a, b, out):
    with open(out, 'w') as f:
        for p in (a, b):
            for l in open(p):
                if l.strip() and not l.startswith('#'): f.write(' '.join(l.split()[:4]) + '\n')
    return out
res = {'log': name, 'seed': seed, 'cross_relations': ncross}
res['single'] = evalr(f"{root}/full/trajectory.txt")
# The initial pose: the map's own last pose (one scan before the second
# half starts, in the map's frame; the whole-log run's frame drifts from it).
mp = traj(f"{root}/map/trajectory.txt")[-1]
ip = f"{mp[1]},{mp[2]},{math.degrees(mp[3])}"
for tag, extra in (('loc', []), ('loc_pose', [f'--initial-pose={ip}'])):
    out = f"{root}/{tag}"
    run([B('gbaram-localize'), '--quiet', '--seed', seed, *extra, '--out', out, cfg, f"{root}/map", second])
    j = json.load(open(f"{out}/localization.json"))
    res[tag] = {k: j[k] for k in ('scans', 'localized_scans', 'first_fix_s', 'relocalizations', 'lost_episodes', 'realtime_factor')}
    res[tag]['posed_pct'] = 100.0 * j['localized_scans'] / max(1, j['scans'])
    res[tag]['cross'] = evalr(merged(f"{root}/map/trajectory.txt", f"{out}/trajectory.txt", f"{out}/merged.txt"))
res['continue'] = {}
if not os.environ.get("SKIP_CONTINUE"):
    slam(f"{root}/cont", second, ['--continue', f"{root}/map"])
    res['continue']['cross'] = evalr(f"{root}/cont/trajectory.txt")
def places(p):
    import xml.etree.ElementTree as ET
    n = 0
    for l in open(p):
        if '<node ' in l: n += 1
    return n
if not os.environ.get("SKIP_CONTINUE"):
    res['continue']['places_map'] = places(f"{root}/map/topology.graphml")
    res['continue']['places_merged'] = places(f"{root}/cont/topology.graphml")
# Kidnapping: cold starts on 30 s pieces of the second half; truth = the
# localization with the initial pose (map frame), else the single run.
# The map's frame is the first half's run; the whole-log run drifts from it
# (up to about 1 m on ACES), so where the localization with the initial pose
# has a pose within 0.15 s, that is the truth, else the whole-log run.
lp = traj(f"{root}/loc_pose/trajectory.txt")
lpt = [p[0] for p in lp]
ft = [p[0] for p in full]
def truth(t):
    i = bisect.bisect_left(lpt, t)
    for k in (i - 1, i):
        if 0 <= k < len(lp) and abs(lp[k][0] - t) < 0.15: return lp[k]
    i = min(bisect.bisect_left(ft, t), len(ft) - 1)
    return full[i]
rng = random.Random(int(seed) * 1000 + len(name))
ok5 = fixed = wrong = 0
sec_t = [t for t in lt if t >= tmid and t < max(lt) - 30]
for k in range(nk):
    t0 = rng.choice(sec_t)
    piece = f"{root}/kid{k}.clf"; write(piece, t0, t0 + 30)
    out = f"{root}/kid{k}"
    run([B('gbaram-localize'), '--quiet', '--seed', seed, '--out', out, cfg, f"{root}/map", piece])
    j = json.load(open(f"{out}/localization.json"))
    tr = traj(f"{out}/trajectory.txt")
    if not tr: continue
    fixed += 1
    if j['first_fix_s'] is not None and j['first_fix_s'] <= 5.0: ok5 += 1
    t, x, y, th = tr[0]
    g = truth(t)
    d = math.hypot(x - g[1], y - g[2]); a = abs(math.degrees(math.remainder(th - g[3], 2 * math.pi)))
    if d > 0.5 or a > 5: wrong += 1; print("wrong fix", name, k, t0, d, a)
res['kidnap'] = {'starts': nk, 'fixed': fixed, 'fixed_within_5s': ok5, 'wrong': wrong}
print(json.dumps(res))
json.dump(res, open(f"{root}/result.json", 'w'), indent=1)
