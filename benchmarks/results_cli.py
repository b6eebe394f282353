"""The command line of a benchmark whose README table is rendered from its results file."""

import argparse
import json
from collections.abc import Callable
from pathlib import Path


def run_or_render(doc: str, results: Path, render: Callable[[dict], str], main: Callable[[], None]) -> None:
    """Run ``main``, or with ``--render`` print ``render`` of the results file; ``doc`` is the script's docstring."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--render", action="store_true", help="print the README table from the results file")
    if parser.parse_args().render:
        print(render(json.loads(Path(results).read_text())))
    else:
        main()
