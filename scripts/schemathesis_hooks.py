"""schemathesis hooks (scripts/schemathesis.sh): schema-valid requests put into the rules
across fields, so that `positive_data_acceptance` can hold the service to its document.

The OpenAPI document states every rule on one field: the lengths, the items' ranges, the range
of every number the validator bounds on its own, the deployers' names. JSON Schema cannot state
a rule that compares two fields, and SPEC §2 has several: a position inside the area, `a <= b`
in a window, a payload within the fleet's capacity, the lattice's layer and node limits,
weights that sum to 1, unique ids, simple polygons, zones that hold no task. Each repair below
is one of those rules, read from SPEC §2 and the document's descriptions, written here
independently of the validator: a rule that the validator adds, and this file does not know,
shows up as a rejected positive case.

Negative cases (and cases that schemathesis marks as probes) pass unchanged.
"""

import math

import schemathesis

# SPEC §2 limits (the document states them as `maximum`s; repeated here only to repair).
MAX_LAYERS = 101
MAX_LATTICE_NODES = 2_000_000
MAX_ALT_M = 2000.0
MAX_AREA_M = 20_000.0
DEFAULT_ALT_M = [30.0, 200.0]
DEFAULT_MIN_FLIGHT_ALT_M = 30.0
DEFAULT_MAX_PAYLOAD_KG = 15.0
DEFAULT_DH_M = 10.0
DEFAULT_GRID_K = 100


def _positive(case):
    meta = getattr(case, "meta", None)
    generation = getattr(meta, "generation", None)
    mode = getattr(generation, "mode", None)
    return bool(getattr(mode, "is_positive", False))


def _clamp(x, lo, hi):
    return min(max(x, lo), hi)


def _square(x0, y0, side):
    return [[x0, y0], [x0 + side, y0], [x0 + side, y0 + side], [x0, y0 + side]]


def repair_scenario(s):
    """The rules across fields of a scenario, made to hold."""
    if not isinstance(s, dict) or not isinstance(s.get("area_m"), list):
        return s
    w, h = s["area_m"]
    ecsn = s.setdefault("ecsn", {})
    alt = sorted(ecsn.get("alt_m", DEFAULT_ALT_M))
    ecsn["alt_m"] = alt
    top = alt[1]
    fleet = s.setdefault("fleet", {})
    max_payload = fleet.get("max_payload_kg", DEFAULT_MAX_PAYLOAD_KG)

    # Positions in degrees need a geo origin and must agree with the metres: metres only.
    s.pop("depot_deg", None)
    s.pop("area_polygon_deg", None)
    depot = s.get("depot_m") or [0.0, 0.0, 0.0]
    s["depot_m"] = [min(depot[0], w), min(depot[1], h), min(depot[2], max(top, 0.0))]

    ids = set()
    for t in s.get("tasks", []):
        t.pop("pos_deg", None)
        pos = t.get("pos_m") or [w / 2, h / 2]
        t["pos_m"] = [min(pos[0], w), min(pos[1], h)]
        t["payload_kg"] = min(t["payload_kg"], max_payload)
        t["window_s"] = sorted(t["window_s"])
        if t["id"] in ids:
            t["id"] = next(n for n in range(len(ids) + 1) if n not in ids)
        ids.add(t["id"])

    # The drawn area: the rectangle itself (every task lies in it).
    if "area_polygon_m" in s:
        s["area_polygon_m"] = [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
    # No-fly zones: unique ids, floor below ceiling, and outside the area (so that neither the
    # depot nor a task lies in one), small squares apart from each other.
    zones = []
    for j, z in enumerate(s.get("no_fly", [])):
        z.pop("polygon_deg", None)
        z["id"] = f"zone-{j}"
        z["polygon_m"] = _square(-MAX_AREA_M + 10.0 * j, -MAX_AREA_M, 5.0)
        lo, hi = sorted([z.get("floor_m", 0.0), z.get("ceiling_m", MAX_ALT_M)])
        if lo == hi:
            lo, hi = (lo - 1.0, hi) if lo > 0 else (lo, hi + 1.0)
        z["floor_m"], z["ceiling_m"] = lo, hi
        zones.append(z)
    if "no_fly" in s:
        s["no_fly"] = zones

    # The lattice: at most MAX_LAYERS layers and MAX_LATTICE_NODES nodes, and one layer between
    # the lowest flight altitude and the top.
    sampling = s.setdefault("sampling", {})
    dh = sampling.get("dh_m", DEFAULT_DH_M)
    if math.floor(top / dh) + 1 > MAX_LAYERS:
        dh = top / (MAX_LAYERS - 1) * (1 + 1e-9)
        sampling["dh_m"] = dh
    layers = math.floor(top / dh) + 1
    k = sampling.get("grid_k", DEFAULT_GRID_K)
    if k * k * layers > MAX_LATTICE_NODES:
        sampling["grid_k"] = int(math.isqrt(MAX_LATTICE_NODES // layers))
    min_flight = min(fleet.get("min_flight_alt_m", DEFAULT_MIN_FLIGHT_ALT_M), top)
    highest_layer = math.floor(top / dh + 1e-9) * dh
    if math.ceil(min_flight / dh - 1e-9) > math.floor(top / dh + 1e-9):
        min_flight = highest_layer
    fleet["min_flight_alt_m"] = min_flight

    weights = s.setdefault("weights", {})
    phase = weights.get("phase", [0.3, 0.3, 0.4])
    total = sum(phase)
    weights["phase"] = [p / total for p in phase] if total > 0 else [0.3, 0.3, 0.4]
    if abs(sum(weights["phase"]) - 1.0) > 1e-9:
        weights["phase"][2] = 1.0 - weights["phase"][0] - weights["phase"][1]
    return s


def repair_deployment(d, s):
    """Every station inside the area and under the altitude limit."""
    if not isinstance(d, dict) or not isinstance(s, dict):
        return d
    w, h = s["area_m"]
    d["bs"] = [[min(q[0], w), min(q[1], h), min(q[2], MAX_ALT_M)] for q in d.get("bs", [])]
    return d


def repair_feature_collection(fc):
    """A FeatureCollection that describes a scenario (docs/FIELD.md): the generated Points as
    tasks inside a small area near the first generated Point, one depot, one area Polygon."""
    if not isinstance(fc, dict):
        return fc
    # The body's schema is any object: read what looks like a Point's [lon, lat], skip the rest.
    def number(x):
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            return False
        return abs(x) <= 1e300 and math.isfinite(x)

    points = []
    features = fc.get("features")
    for f in features if isinstance(features, list) else []:
        g = f.get("geometry") if isinstance(f, dict) else None
        c = g.get("coordinates") if isinstance(g, dict) and g.get("type") == "Point" else None
        if isinstance(c, list) and len(c) >= 2 and number(c[0]) and number(c[1]):
            points.append((float(c[0]), float(c[1])))
    lon0 = _clamp(points[0][0], -179.0, 179.0) if points else 0.0
    lat0 = _clamp(points[0][1], -80.0, 80.0) if points else 0.0
    side = 0.01  # degrees: about a kilometre
    frac = lambda x: x % 1.0
    features = [
        {
            "type": "Feature",
            "properties": {"kind": "area"},
            "geometry": {
                "type": "Polygon",
                "coordinates": [
                    [[lon0, lat0], [lon0 + side, lat0], [lon0 + side, lat0 + side], [lon0, lat0 + side], [lon0, lat0]]
                ],
            },
        },
        {
            "type": "Feature",
            "properties": {"kind": "depot"},
            "geometry": {"type": "Point", "coordinates": [lon0 + side / 2, lat0 + side / 2]},
        },
    ]
    for i, (lon, lat) in enumerate(points[:50]):
        features.append(
            {
                "type": "Feature",
                "properties": {"kind": "task", "id": i, "payload_kg": 1.0},
                "geometry": {
                    "type": "Point",
                    "coordinates": [lon0 + side * (0.05 + 0.9 * frac(lon)), lat0 + side * (0.05 + 0.9 * frac(lat))],
                },
            }
        )
    if len(features) == 2:
        features.append(
            {
                "type": "Feature",
                "properties": {"kind": "task", "payload_kg": 1.0},
                "geometry": {"type": "Point", "coordinates": [lon0 + side / 4, lat0 + side / 4]},
            }
        )
    # Foreign members are dropped: RFC 7946 §7.1 reserves `coordinates`, `geometry` and the like,
    # and `bbox` has its own form.
    return {"type": "FeatureCollection", "features": features}


def quick(s):
    """A plan that finishes in a fraction of a second (one in four in about a second), with a
    geo origin in one of two cases: so that the stateful phase finds its jobs done, with their
    GeoJSON and missions, and some still running to cancel (the hard-limit tests of
    crates/hdnf-http/tests/api.rs plan at the input limits)."""
    # One job in four a little longer (about a second), so that a cancel finds some running.
    longer = sum(t["id"] for t in s["tasks"]) % 4 == 1
    s["tasks"] = s["tasks"][: 20 if longer else 6]
    ecsn = s.setdefault("ecsn", {})
    ecsn["max_bs"] = min(ecsn.get("max_bs", 15), 12 if longer else 6)
    sampling = s.setdefault("sampling", {})
    sampling["grid_k"] = min(sampling.get("grid_k", DEFAULT_GRID_K), 60 if longer else 24)
    sampling["mv"] = min(sampling.get("mv", 15), 15)
    sampling["corridor_density"] = min(sampling.get("corridor_density", 20), 20)
    s.setdefault("fleet", {})["uavs"] = min(s["fleet"].get("uavs", 7), 4)
    if "geo_origin" not in s and sum(t["id"] for t in s["tasks"]) % 2 == 0:
        s["geo_origin"] = {"lat_deg": 47.0, "lon_deg": 8.0, "alt_m": 400.0}
    return s


@schemathesis.hook
def map_case(ctx, case):
    if not _positive(case) or not isinstance(case.body, dict):
        return case
    body = case.body
    if case.operation.path.endswith("/scenarios/from-geojson"):
        case.body = repair_feature_collection(body)
        return case
    if isinstance(body.get("scenario"), dict):
        body["scenario"] = repair_scenario(body["scenario"])
        if "deployment" not in body:
            body["scenario"] = quick(body["scenario"])
        if isinstance(body.get("deployment"), dict):
            body["deployment"] = repair_deployment(body["deployment"], body["scenario"])
    return case
