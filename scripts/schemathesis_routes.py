"""Which job routes schemathesis reached with a real job (scripts/schemathesis.sh): reads the
service's access log (tower_http at debug), counts the answers of each job route by status,
and fails if a route never answered with a 2xx (so was never reached with a job that the
stateful phase created with `POST /api/v1/jobs` and followed through the document's links)."""

import collections
import re
import sys

JOB_ROUTES = [
    ("GET", "/api/v1/jobs/{id}"),
    ("DELETE", "/api/v1/jobs/{id}"),
    ("GET", "/api/v1/jobs/{id}/result"),
    ("GET", "/api/v1/jobs/{id}/events"),
    ("POST", "/api/v1/jobs/{id}/cancel"),
    ("GET", "/api/v1/jobs/{id}/recording.rrd"),
    ("GET", "/api/v1/jobs/{id}/plan.geojson"),
    ("GET", "/api/v1/jobs/{id}/missions.json"),
]
LINE = re.compile(r"request\{method=(\w+) uri=(\S+) .*finished processing request .*status=(\d+)")


def route(uri):
    path = uri.split("?", 1)[0]
    m = re.fullmatch(r"/api/v1/jobs/([^/]+)(/[^/]+)?", path)
    if not m:
        return path
    return "/api/v1/jobs/{id}" + (m.group(2) or "")


def main(log):
    seen = collections.defaultdict(collections.Counter)
    with open(log, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = LINE.search(line)
            if m:
                seen[(m.group(1), route(m.group(2)))][m.group(3)] += 1
    missing = []
    for method, path in JOB_ROUTES:
        counts = seen.get((method, path), collections.Counter())
        reached = sum(n for s, n in counts.items() if s.startswith("2"))
        shown = ", ".join(f"{s}: {n}" for s, n in sorted(counts.items())) or "never called"
        print(f"{'ok  ' if reached else 'FAIL'} {method} {path}: {shown}")
        if not reached:
            missing.append(f"{method} {path}")
    if missing:
        print("schemathesis never reached with a job: " + ", ".join(missing), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1])
