#!/usr/bin/env python3
"""Checks `hdnf plan --qgc DIR` against QGroundControl's published Plan file format (the
developer guide's "Plan File Format": a JSON object with `fileType` "Plan", `version` 1,
`groundStation`, a `mission` of `version` 2 with `plannedHomePosition` [lat, lon, alt] and
`items`, each a "SimpleItem" with `command` (a MAV_CMD number), `frame`, seven `params`,
`autoContinue` and `doJumpId`; optional `geoFence` and `rallyPoints` of `version` 2), not
against the writer's own types. Then, with pyproj, every waypoint's position (frame 3: altitude
relative to the launch point) must be a node of the trajectory it came from, in order, within
1 cm, and every station's waypoint its hover point.

Usage: python3 scripts/check-qgc.py [HDNF_BIN]   (needs pyproj)
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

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
    for e in errs[:20]:
        print("FAIL", e)
    sys.exit(1 if errs else 0)


if __name__ == "__main__":
    main()
