"""RAFT 2.0.4 as a user runs it: the 12 verification cases in one process at RAFT's stock frequency step.

The design is :func:`raft_cases.build_cases_design` (RAFT's OC3 input with our mooring, RNA,
operating-point table and drag coefficient) on RAFT's default 0.005 Hz grid, without the ballast
tuning of the peer comparison: ``raft.Model``, ``analyzeUnloaded``, ``analyzeCases``. Run with the
python of a virtualenv holding ``openraft==2.0.4 pyyaml``; ``benchmarks/bench_speed.py`` times the
whole process. Prints the time of ``analyzeCases`` [s] on its last line.

``raft_process.py FILE`` runs a RAFT file as it is instead (``fowt-mdao export-raft``'s, say) and
first prints RAFT's platform mass [kg] and CG height [m].
"""

import sys
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from raft_cases import CASES_YAML, build_cases_design  # noqa: E402
from raft_peer import DEFAULT_YAML, DESIGN_YAML, load_ours, silenced  # noqa: E402

RAFT_MIN_FREQ_HZ = 0.005  # RAFT's default ``settings.min_freq`` (also its bin width)


def main() -> None:
    """Build the 12-case RAFT design and analyse it once."""
    import raft

    if len(sys.argv) > 1:
        design = yaml.safe_load(Path(sys.argv[1]).read_text(encoding="utf-8"))
    else:
        cases = yaml.safe_load(CASES_YAML.read_text(encoding="utf-8"))["cases"]
        design = build_cases_design(DEFAULT_YAML, load_ours(DESIGN_YAML), cases, RAFT_MIN_FREQ_HZ)
    with silenced():
        model = raft.Model(design)
        model.analyzeUnloaded()
        fowt = model.fowtList[0]
        t0 = time.perf_counter()
        model.analyzeCases()
    if len(sys.argv) > 1:
        print(f"platform mass {fowt.m_sub:.6g} kg, CG {fowt.rCG_sub[2]:.3f} m; {len(design['cases']['data'])} cases")
    print(f"{time.perf_counter() - t0:.3f}")


if __name__ == "__main__":
    main()
