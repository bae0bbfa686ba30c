#!/usr/bin/env python3
"""Checks `hdnf plan --qgc DIR` against QGroundControl's published Plan file format (the
developer guide's "Plan File Format": a JSON object with `fileType` "Plan", `version` 1,
`groundStation`, a `mission` of `version` 2 with `plannedHomePosition` [lat, lon, alt] and
`items`, each a "SimpleItem" with `command` (a MAV_CMD number), `frame`, seven `params`,
`autoContinue` and `doJumpId`; optional `geoFence` and `rallyPoints` of `version` 2), not
against the writer's own types. Then, with pyproj, every waypoint's position (frame 3: altitude
relative to the launch point) must be a node of the trajectory it came from, in order, within
1 cm, and every station's waypoint its hover point.

A second plan has a no-fly zone from the ground up, beside the depot: each mission's
`geoFence` then holds it as an exclusion polygon (`inclusion` false, `polygon` of [lat, lon],
`version` 1) whose vertices pyproj puts on the zone's within 1 cm, and shapely finds no point of
any mission's flight (every metre between its positions) inside it; a station mission then flies
out and back round it and ends with a landing.

Usage: python3 scripts/check-qgc.py [HDNF_BIN]   (needs pyproj)
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

import shapely
import shapely.geometry

from enu import topocentric

# MAV_CMD numbers (MAVLink common.xml): what a delivery or station mission may use.
TAKEOFF, WAYPOINT, LOITER_TIME, RTL, LAND, DELAY = 22, 16, 19, 20, 21, 93
ALLOWED = {TAKEOFF, WAYPOINT, LOITER_TIME, RTL, LAND, DELAY}
WITH_POSITION = {TAKEOFF, WAYPOINT, LOITER_TIME, LAND}
FRAME_MISSION, FRAME_GLOBAL_RELATIVE_ALT = 2, 3
TOL_M = 0.01
ORIGIN = (60.0, 10.0, 5.0)




def check_format(name, p, errs):
    def need(cond, what):
        if not cond:
            errs.append(f"{name}: {what}")
        return cond
    need(p.get("fileType") == "Plan", 'fileType must be "Plan"')
    need(p.get("version") == 1, "version must be 1")
    need(isinstance(p.get("groundStation"), str), "groundStation must be a string")
    for opt in ("geoFence", "rallyPoints"):
        if opt in p:
            need(p[opt].get("version") == 2, f"{opt}.version must be 2")
    for k, poly in enumerate(p.get("geoFence", {}).get("polygons", [])):
        tag = f"geoFence.polygons[{k}]"
        need(isinstance(poly.get("inclusion"), bool), f"{tag}: inclusion must be a boolean")
        need(poly.get("version") == 1, f"{tag}: version must be 1")
        pts = poly.get("polygon")
        if need(isinstance(pts, list) and len(pts) >= 3, f"{tag}: polygon must hold at least 3 vertices"):
            need(all(isinstance(q, list) and len(q) == 2 and -90 <= q[0] <= 90 and -180 <= q[1] <= 180 for q in pts),
                 f"{tag}: every vertex is [lat, lon]")
    m = p.get("mission")
    if not need(isinstance(m, dict), "mission must be an object"):
        return []
    need(m.get("version") == 2, "mission.version must be 2")
    home = m.get("plannedHomePosition")
    need(isinstance(home, list) and len(home) == 3, "mission.plannedHomePosition must be [lat, lon, alt]")
    items = m.get("items")
    if not need(isinstance(items, list) and items, "mission.items must hold at least one item"):
        return []
    for k, it in enumerate(items):
        tag = f"item {k}"
        need(it.get("type") == "SimpleItem", f"{tag}: type must be SimpleItem")
        need(it.get("command") in ALLOWED, f"{tag}: command {it.get('command')} is not one of {sorted(ALLOWED)}")
        need(it.get("doJumpId") == k + 1, f"{tag}: doJumpId must count from 1")
        need(isinstance(it.get("autoContinue"), bool), f"{tag}: autoContinue must be a boolean")
        ps = it.get("params")
        if not need(isinstance(ps, list) and len(ps) == 7, f"{tag}: params must have 7 entries"):
            continue
        if it.get("command") in WITH_POSITION:
            need(it.get("frame") == FRAME_GLOBAL_RELATIVE_ALT, f"{tag}: a positioned item must use frame 3")
            need(-90 <= ps[4] <= 90 and -180 <= ps[5] <= 180, f"{tag}: latitude/longitude out of range")
        else:
            need(it.get("frame") == FRAME_MISSION, f"{tag}: an item without a position must use frame 2")
        if it.get("command") == DELAY:
            need(ps[0] > 0, f"{tag}: a delay must last")
    need(items[0].get("command") == TAKEOFF, "the first item must be a takeoff")
    return items


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "target/release/hdnf"
    errs = []
    with tempfile.TemporaryDirectory() as tmp:
        s = json.loads(subprocess.run([binary, "scenario", "--area", "3000", "--seed", "2"],
                                      check=True, capture_output=True, text=True).stdout)
        s["geo_origin"] = {"lat_deg": ORIGIN[0], "lon_deg": ORIGIN[1], "alt_m": ORIGIN[2]}
        sp, rp, out = os.path.join(tmp, "s.json"), os.path.join(tmp, "r.json"), os.path.join(tmp, "qgc")
        json.dump(s, open(sp, "w"))
        subprocess.run([binary, "plan", "--scenario", sp, "--out", rp, "--qgc", out],
                       check=True, capture_output=True, text=True)
        r = json.load(open(rp))
        enu = topocentric(ORIGIN)
        home_z = s["depot_m"][2]
        files = sorted(glob.glob(os.path.join(out, "*.plan")))
        flying = [u for u in r["uavs"] if len(u["trajectory"]) >= 2]
        if len(files) != len(flying) + len(r["deployment"]["bs"]):
            errs.append(f"{len(files)} missions for {len(flying)} flying UAVs and {len(r['deployment']['bs'])} stations")
        worst, waypoints = 0.0, 0
        for path in files:
            name = os.path.basename(path)
            items = check_format(name, json.load(open(path)), errs)
            pos = []
            for it in items:
                if it.get("command") in WITH_POSITION:
                    lat, lon, rel = it["params"][4], it["params"][5], it["params"][6]
                    e, n, u = enu(lon, lat, ORIGIN[2])
                    pos.append((it["command"], (e, n, rel + home_z)))
            if name.startswith("delivery-"):
                uav = next(u for u in r["uavs"] if u["id"] == int(name[9:-5]))
                nodes = [p[:3] for p in uav["trajectory"]]
                if items and items[-1].get("command") != LAND:
                    errs.append(f"{name}: a delivery mission must end with a landing")
                j = 0
                for cmd, p in pos:
                    if cmd != WAYPOINT:
                        continue
                    waypoints += 1
                    # The next trajectory node at this position, in order.
                    while j < len(nodes) and max(abs(p[0] - nodes[j][0]), abs(p[1] - nodes[j][1]), abs(p[2] - nodes[j][2])) > TOL_M:
                        j += 1
                    if j == len(nodes):
                        errs.append(f"{name}: waypoint {p} is no node of the trajectory, in order")
                        break
                    worst = max(worst, max(abs(p[0] - nodes[j][0]), abs(p[1] - nodes[j][1]), abs(p[2] - nodes[j][2])))
            else:
                q = r["deployment"]["bs"][int(name[8:-5])]
                wp = [p for cmd, p in pos if cmd == WAYPOINT]
                if items and items[-1].get("command") != RTL:
                    errs.append(f"{name}: a station mission must end with a return to launch")
                if len(wp) != 1:
                    errs.append(f"{name}: one waypoint, at the hover point, expected")
                else:
                    d = max(abs(wp[0][k] - q[k]) for k in range(3))
                    worst = max(worst, d)
                    waypoints += 1
        print(f"{'ok  ' if not errs else 'FAIL'} {len(files)} missions, {waypoints} waypoints, each a trajectory node or a hover "
              f"point, largest difference from pyproj {worst * 1e6:.2f} µm")

        # With a no-fly zone from the ground up next to the depot.
        ring = [[400, 0], [700, 0], [700, 1800], [400, 1800]]
        zone = shapely.geometry.Polygon(ring)
        s["tasks"] = [t for t in s["tasks"] if not zone.buffer(20).intersects(shapely.geometry.Point(t["pos_m"]))]
        s["no_fly"] = [{"id": "fire", "polygon_m": ring, "floor_m": 0, "ceiling_m": 2000}]
        out2 = os.path.join(tmp, "qgc-zone")
        json.dump(s, open(sp, "w"))
        subprocess.run([binary, "plan", "--scenario", sp, "--out", rp, "--qgc", out2],
                       check=True, capture_output=True, text=True)
        before = len(errs)
        fence_worst, inside, detours, n = 0.0, 0, 0, 0
        for path in sorted(glob.glob(os.path.join(out2, "*.plan"))):
            name = os.path.basename(path)
            p = json.load(open(path))
            items = check_format(name, p, errs)
            n += 1
            fences = p.get("geoFence", {}).get("polygons", [])
            if len(fences) != 1 or fences[0].get("inclusion") is not False:
                errs.append(f"{name}: one exclusion fence expected, got {fences}")
            else:
                got = [enu(q[1], q[0], ORIGIN[2])[:2] for q in fences[0]["polygon"]]
                best = min(max(max(abs(g[0] - w[0]), abs(g[1] - w[1])) for g, w in zip(got, order))
                           for order in [ring[k:] + ring[:k] for k in range(4)] + [(ring[::-1])[k:] + (ring[::-1])[:k] for k in range(4)])
                fence_worst = max(fence_worst, best)
            pts = [enu(it["params"][5], it["params"][4], ORIGIN[2])[:2] for it in items if it.get("command") in WITH_POSITION]
            if len(pts) >= 2:
                line = shapely.geometry.LineString(pts)
                dense = [line.interpolate(d) for d in range(0, int(line.length) + 1)]
                inside += sum(1 for q in dense if zone.intersects(q))
            if name.startswith("station-"):
                if items and items[-1].get("command") != LAND:
                    errs.append(f"{name}: with a zone a station mission ends with a landing")
                detours += int(len(pts) > 4)
        if fence_worst > TOL_M:
            errs.append(f"the fence's vertices differ from the zone's by {fence_worst:.4f} m")
        if inside:
            errs.append(f"{inside} points of the missions' flights lie in the zone")
        if detours == 0:
            errs.append("no station mission goes round the zone, so the check tests nothing")
        print(f"{'ok  ' if len(errs) == before else 'FAIL'} with a no-fly zone: {n} missions, each with the zone as its exclusion fence "
              f"(vertices within {fence_worst * 1e6:.2f} µm of pyproj's), {inside} flight points inside it, "
              f"{detours} station missions round it")
    for e in errs[:20]:
        print("FAIL", e)
    sys.exit(1 if errs else 0)


if __name__ == "__main__":
    main()
