"""The small design-load-case file the CLI tests share: fatigue cases F03 (0.6) and F05 (0.4) plus the ultimate ones."""

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def small_dlc(**edits) -> dict:
    """``cases/design_load_cases.yaml`` cut to F03, F05 and the ultimate cases; ``edits`` as dotted keys."""
    data = yaml.safe_load((ROOT / "cases" / "design_load_cases.yaml").read_text())
    keep = {"F03": 0.6, "F05": 0.4}
    data["cases"] = {
        cid: c | ({"probability": keep[cid]} if cid in keep else {})
        for cid, c in data["cases"].items()
        if cid in keep or c["kind"] == "ultimate"
    }
    for dotted, value in edits.items():
        node, keys = data, dotted.split(".")
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    return data
