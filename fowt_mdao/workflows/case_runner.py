"""Set-up once per command: one OpenMDAO problem per case structure, re-run for each of its cases."""

from collections.abc import Iterator

from fowt_mdao import om
from fowt_mdao.config.dlc_schema import DesignLoadCases
from fowt_mdao.config.schema import CasesFile, Design
from fowt_mdao.model import build_problem, set_case_environment
from fowt_mdao.physics.physics_errors import EquilibriumError, PhysicsError


def _physics_cause(exc: BaseException | None) -> PhysicsError | None:
    """The named physics error behind an OpenMDAO AnalysisError, if any."""
    while exc is not None:
        if isinstance(exc, PhysicsError):
            return exc
        exc = exc.__cause__ or exc.__context__
    return None


def run_model_named(prob: om.Problem) -> None:
    """Run the model; re-raise the named physics error behind a failure, else EquilibriumError."""
    try:
        prob.run_model()
    except om.AnalysisError as exc:
        cause = _physics_cause(exc)
        if cause is not None:
            raise cause from exc
        raise EquilibriumError(f"no static equilibrium: {exc}") from exc


def reset_warm_starts(prob: om.Problem) -> None:
    """Put every subsystem that warm-starts from its last solve back to its state after set-up.

    The static equilibrium restarts from still water and MoorPy from a freshly built system, so a
    case gives the same result whichever case ran before it on the same problem.
    """
    for system in prob.model.system_iter(include_self=True, recurse=True):
        reset = getattr(system, "reset_warm_start", None)
        if reset is not None:
            reset()


class CaseRunner:
    """The cases of one command on as few problems as their structure allows, set up once each.

    Cases share a problem when their case groups are built alike: waves, wind, fatigue damage (for
    a fatigue case of ``fatigue``'s probabilities), JONSWAP gamma and phase seed; a case without
    fatigue damage also runs on a problem that computes it, which it then ignores. The problem's
    one case group is named after the first case that needed it (its *slot*); a later case sets its
    sea state and wind there and runs again. Results are read at the slot:
    ``prob.get_val(f"cases.{case_group_name(slot)}.<name>")``.

    Parameters
    ----------
    design, cases
        Validated design and cases file (or design-load-case file).
    model, cache_dir, cases_path, comm
        As for :func:`fowt_mdao.model.build_problem`.
    fatigue : dict, optional
        :func:`fowt_mdao.options.fatigue_options` of a design-load-case file; its fatigue cases get
        1 h damage outputs. The lifetime sum (Eq. 18) is the caller's.

    """

    def __init__(
        self,
        design: Design,
        cases: CasesFile | DesignLoadCases,
        model: str | None = None,
        cache_dir=None,
        cases_path: str = "<cases>",
        fatigue: dict | None = None,
        comm=None,
    ):
        self.design, self.cases, self.model = design, cases, model
        self.cache_dir, self.cases_path, self.fatigue, self.comm = cache_dir, cases_path, fatigue, comm
        self._problems: dict[tuple, tuple[om.Problem, str]] = {}

    def _structure(self, cid: str) -> tuple:
        case = self.cases.cases[cid]
        seed = self.cases.analysis.seed if case.seed is None else case.seed
        fatigue = self.fatigue is not None and cid in self.fatigue["probabilities"]
        return case.has_waves, case.has_wind, fatigue, case.gamma, seed

    def _problem(self, cid: str) -> tuple[om.Problem, str]:
        key = self._structure(cid)
        with_fatigue = (*key[:2], True, *key[3:])
        if not key[2] and with_fatigue in self._problems:
            key = with_fatigue  # fatigue damage computed and left unread costs less than a set-up
        if key not in self._problems:
            fatigue = None
            if key[2]:
                fatigue = self.fatigue | {"probabilities": {cid: self.fatigue["probabilities"][cid]}}
            prob = build_problem(
                self.design,
                self.cases,
                [cid],
                model=self.model,
                cache_dir=self.cache_dir,
                cases_path=self.cases_path,
                fatigue=fatigue,
                comm=self.comm,
                statics_partials="balance",  # run only: no total derivatives
            )
            prob.final_setup()
            self._problems[key] = (prob, cid)
        return self._problems[key]

    def run(self, cid: str) -> tuple[om.Problem, str]:
        """Run one case; returns its problem and slot (the case id its results are read under).

        Raises
        ------
        PhysicsError
            The named physics failure of the case (:func:`run_model_named`).

        """
        prob, slot = self._problem(cid)
        set_case_environment(prob, slot, self.cases.cases[cid])
        reset_warm_starts(prob)
        run_model_named(prob)
        return prob, slot

    def run_all(self, case_ids: list[str]) -> Iterator[tuple[str, om.Problem, str]]:
        """Run the cases in order, yielding (case id, problem, slot) after each."""
        for cid in case_ids:
            prob, slot = self.run(cid)
            yield cid, prob, slot
