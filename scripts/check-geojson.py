#!/usr/bin/env python3
"""Checks `hdnf plan --geojson` with independent tools, at three origins (the equator, 60° N and
a southern-hemisphere point):
- the PyPI `geojson` package validates the file (RFC 7946 structure), and shapely finds every
  geometry valid, with the area's exterior ring counter-clockwise (the right-hand rule);
- pyproj (PROJ's `cart` + `topocentric` pipeline on WGS 84) turns every station, task, depot and
  route vertex back into the local ENU frame, and it agrees with the plan's own metres (the
  result JSON) within 1 cm.

Usage: python3 scripts/check-geojson.py [HDNF_BIN]   (needs geojson, shapely, pyproj)
"""
import json
import os
import subprocess
import sys
import tempfile

import geojson
from enu import topocentric
import shapely.geometry

ORIGINS = [(0.0, 0.0, 0.0), (60.0, 10.0, 100.0), (-33.9, 151.2, 20.0)]
TOL_M = 0.01




def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "target/release/hdnf"
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        base = json.loads(subprocess.run([binary, "scenario", "--area", "3000", "--seed", "0"],
                                         check=True, capture_output=True, text=True).stdout)
        for origin in ORIGINS:
            s = dict(base, geo_origin={"lat_deg": origin[0], "lon_deg": origin[1], "alt_m": origin[2]})
            sp, rp, gp = (os.path.join(tmp, n) for n in ("s.json", "r.json", "g.geojson"))
            json.dump(s, open(sp, "w"))
            subprocess.run([binary, "plan", "--scenario", sp, "--out", rp, "--geojson", gp],
                           check=True, capture_output=True, text=True)
            r = json.load(open(rp))
            text = open(gp).read()
            obj = geojson.loads(text)
            name = f"origin {origin}"
            if not obj.is_valid:
                failures.append(f"{name}: geojson says invalid: {obj.errors()}")
            fc = json.loads(text)
            enu = topocentric(origin)
            worst = 0.0
            checked = 0

            def near(coords, want):
                nonlocal worst, checked
                e, n, u = enu(*coords)
                d = max(abs(e - want[0]), abs(n - want[1]), abs(u - want[2]))
                worst = max(worst, d)
                checked += 1

            routes = {u["id"]: u for u in r["uavs"]}
            for f in fc["features"]:
                geom = shapely.geometry.shape(f["geometry"])
                if not geom.is_valid:
                    failures.append(f"{name}: shapely finds a {f['properties']['kind']} invalid")
                p = f["properties"]
                kind = p["kind"]
                if kind == "area":
                    if not geom.exterior.is_ccw:
                        failures.append(f"{name}: the area's exterior ring is not counter-clockwise")
                elif kind == "station":
                    near(f["geometry"]["coordinates"], p["pos_m"])
                elif kind == "depot":
                    near(f["geometry"]["coordinates"], p["pos_m"])
                elif kind == "task":
                    near(f["geometry"]["coordinates"], [p["pos_m"][0], p["pos_m"][1], 0.0])
                elif kind == "route":
                    traj = routes[p["uav"]]["trajectory"]
                    cs = f["geometry"]["coordinates"]
                    if len(cs) != len(traj):
                        failures.append(f"{name}: route {p['uav']} has {len(cs)} vertices, the trajectory {len(traj)}")
                    for c, t in zip(cs, traj):
                        near(c, t[:3])
            placed = [f for f in fc["features"] if f["properties"]["kind"] == "station" and f["properties"]["deployed"]]
            if len(placed) != len(r["deployment"]["bs"]):
                failures.append(f"{name}: {len(placed)} stations in the GeoJSON, {len(r['deployment']['bs'])} in the plan")
            if worst > TOL_M:
                failures.append(f"{name}: pyproj's ENU differs by {worst:.4f} m (> {TOL_M} m)")
            # The check can fail: the same stations against an origin 1e-6° further north
            # (about 0.11 m) must be off by more than the tolerance.
            shifted = topocentric((origin[0] + 1e-6, origin[1], origin[2]))
            st = next(f for f in fc["features"] if f["properties"]["kind"] == "station")
            e, n, u = shifted(*st["geometry"]["coordinates"])
            off = max(abs(e - st["properties"]["pos_m"][0]), abs(n - st["properties"]["pos_m"][1]))
            if off <= TOL_M:
                failures.append(f"{name}: a 1e-6° shift of the origin went unnoticed ({off:.4f} m)")
            print(f"{'ok  ' if worst <= TOL_M else 'FAIL'} {name}: {checked} positions, largest difference from pyproj {worst * 1e6:.2f} µm "
                  f"(a 1e-6° shift of the origin: {off:.3f} m), "
                  f"{len(fc['features'])} features valid by geojson and shapely")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
