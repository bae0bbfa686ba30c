#!/usr/bin/env python3
"""Prints the criterion medians (and their 95 % CI) of the hdnf-core benches.

Run from the workspace root after `cargo bench -p hdnf-core`:
    python3 crates/hdnf-core/benches/medians.py
(the criterion folder is under $CARGO_TARGET_DIR when that is set, else under target/)
"""
import json
import os
import pathlib

root = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", "target")) / "criterion"
groups = ["plan_5000m_35bs", "plan_3000m_15bs", "evaluate", "route_memo_5000m_35bs"]
for g in groups:
    for est in sorted((root / g).glob("**/new/estimates.json")):
        m = json.loads(est.read_text())["median"]
        ci = m["confidence_interval"]
        bench = est.parent.parent.relative_to(root)
        print(f"{str(bench):<48} median {m['point_estimate'] / 1e6:9.3f} ms"
              f"   95 % CI {ci['lower_bound'] / 1e6:9.3f} – {ci['upper_bound'] / 1e6:9.3f} ms")
