#!/usr/bin/env python3
"""Checks `hdnf plan --geojson` with independent tools, at three origins (the equator, 60° N and
a southern-hemisphere point):
- the PyPI `geojson` package validates the file (RFC 7946 structure), and shapely finds every
  geometry valid, with the area's exterior ring counter-clockwise (the right-hand rule);
- pyproj (PROJ's `cart` + `topocentric` pipeline on WGS 84) turns every station, task, depot and
  route vertex back into the local ENU frame, and it agrees with the plan's own metres (the
  result JSON) within 1 cm;
- the scenario has a drawn area given in degrees (converted by pyproj) and three no-fly zones
  (one in degrees, one clockwise): their polygons are counter-clockwise and agree with pyproj
  within 1 cm, and shapely finds no point of any route (every metre) inside a zone between its
  floor and ceiling, nor a station inside one.

Usage: python3 scripts/check-geojson.py [HDNF_BIN]   (needs geojson, shapely, pyproj)
"""
import json
import os
import subprocess
import sys
import tempfile

import geojson
from enu import geodetic, topocentric
import numpy as np
import shapely
import shapely.geometry

ORIGINS = [(0.0, 0.0, 0.0), (60.0, 10.0, 100.0), (-33.9, 151.2, 20.0)]
TOL_M = 0.01




def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "target/release/hdnf"
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        base = json.loads(subprocess.run([binary, "scenario", "--area", "3000", "--seed", "0"],
                                         check=True, capture_output=True, text=True).stdout)
        # A drawn octagon and three zones across the routes, in metres (see `zoned`).
        area_m = [[600, 0], [2400, 0], [3000, 600], [3000, 2400], [2400, 3000], [600, 3000], [0, 2400], [0, 600]]
        zones_m = [("fire", [[900, 600], [1500, 600], [1500, 1400], [900, 1400]], 0, 2000, "deg"),
                   ("helipad", [[2000, 2000], [2200, 2700], [2600, 2100]], 0, 120, "m"),  # clockwise
                   ("crane", [[400, 1800], [700, 1800], [700, 2600], [400, 2600]], 40, 2000, "m")]
        area_poly = shapely.geometry.Polygon(area_m)
        zone_polys = [(z[0], shapely.geometry.Polygon(z[1]), z[2], z[3]) for z in zones_m]
        tasks = [t for t in base["tasks"]
                 if area_poly.covers(shapely.geometry.Point(t["pos_m"]))
                 and not any(zp.intersects(shapely.geometry.Point(t["pos_m"])) for _, zp, _, _ in zone_polys)]
        base = dict(base, tasks=tasks)
        for origin in ORIGINS:
            s = dict(base, geo_origin={"lat_deg": origin[0], "lon_deg": origin[1], "alt_m": origin[2]})
            to_deg = geodetic(origin)

            def deg(ring):
                out = []
                for x, y in ring:
                    lon, lat, _ = to_deg(x, y, 0.0)
                    out.append([lat, lon])
                return out
            s["area_polygon_deg"] = deg(area_m)
            s["no_fly"] = [dict({"id": i, "floor_m": f, "ceiling_m": c},
                                **({"polygon_deg": deg(ring)} if how == "deg" else {"polygon_m": ring}))
                           for i, ring, f, c, how in zones_m]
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
            zones_seen = []
            for f in fc["features"]:
                geom = shapely.geometry.shape(f["geometry"])
                if not geom.is_valid:
                    failures.append(f"{name}: shapely finds a {f['properties']['kind']} invalid")
                p = f["properties"]
                kind = p["kind"]
                if kind in ("area", "area_polygon", "no_fly"):
                    if not geom.exterior.is_ccw:
                        failures.append(f"{name}: the {kind}'s exterior ring is not counter-clockwise")
                    if kind != "area":
                        ring = f["geometry"]["coordinates"][0][:-1]
                        want = p["polygon_m"]
                        # The same vertices, in order up to the reversal of a clockwise input.
                        if len(ring) != len(want):
                            failures.append(f"{name}: {kind} has {len(ring)} vertices, not {len(want)}")
                        got = [enu(c[0], c[1], origin[2])[:2] for c in ring]
                        if not any(max(max(abs(g[0] - w[0]), abs(g[1] - w[1])) for g, w in zip(got, order)) <= TOL_M
                                   for order in (want, want[::-1], want[:1] + want[1:][::-1])):
                            failures.append(f"{name}: {kind} vertices differ from pyproj's by more than {TOL_M} m")
                    if kind == "no_fly":
                        zones_seen.append(p["id"])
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
            if sorted(zones_seen) != sorted(z[0] for z in zones_m):
                failures.append(f"{name}: no-fly zones in the GeoJSON: {zones_seen}")
            # No route point, every metre, inside a zone between its floor and ceiling; no
            # station inside one; and the plan's own count of violations is 0.
            inside = 0
            for u in r["uavs"]:
                pts = np.array([t[:3] for t in u["trajectory"]])
                if len(pts) < 2:
                    continue
                seg = np.diff(pts, axis=0)
                steps = np.maximum(np.ceil(np.linalg.norm(seg, axis=1)), 1).astype(int)
                dense = np.concatenate([pts[i] + np.outer(np.arange(k) / k, seg[i]) for i, k in enumerate(steps)] + [pts[-1:]])
                for _, zp, f, c in zone_polys:
                    zin = (dense[:, 2] >= f) & (dense[:, 2] <= c)
                    inside += int(np.sum(shapely.intersects_xy(zp, dense[zin, 0], dense[zin, 1])))
            for q in r["deployment"]["bs"]:
                for _, zp, f, c in zone_polys:
                    if f <= q[2] <= c and zp.intersects(shapely.geometry.Point(q[0], q[1])):
                        inside += 1
                if not area_poly.buffer(1e-6).covers(shapely.geometry.Point(q[0], q[1])):
                    failures.append(f"{name}: station {q} lies outside the drawn area")
            # The check can fail: the straight tours between the same stops cross the zones.
            stops = {t["id"]: t["pos_m"] for t in s["tasks"]}
            depot = s["depot_m"][:2]
            crossing = sum(1 for u in r["uavs"] if u["tasks"] and any(
                zp.intersects(shapely.geometry.LineString([depot] + [stops[i] for i in u["tasks"]] + [depot]))
                for _, zp, _, _ in zone_polys))
            if crossing == 0:
                failures.append(f"{name}: no straight tour crosses a zone, so the zones test nothing")
            if inside or r["metrics"]["no_fly_slots"]:
                failures.append(f"{name}: {inside} route points or stations in a zone, {r['metrics']['no_fly_slots']} violation slots")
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
                  f"{len(fc['features'])} features valid by geojson and shapely; "
                  f"{len(zones_seen)} no-fly zones, {inside} route points or stations inside them "
                  f"({crossing} of the straight tours cross one)")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
