"""Where an evaluation's runs execute: local processes, or a Dask cluster; resumable.

``fgnl evaluate`` runs every scenario through joblib. Without a scheduler that is joblib's
own process pool (``--jobs N``). With ``--scheduler ADDRESS`` the same calls go to the
workers of a running Dask distributed cluster, through joblib's ``dask`` backend, and with
``--scheduler local:N`` a LocalCluster of N single-threaded worker processes is started on
this machine for the evaluation and stopped after it. Every run takes its randomness from
its own seed, so the rows do not depend on where, or in which order, the runs execute.

The workers never write into the evaluation's folders: each returns its row and the bytes
of the files it wrote (into a temporary folder of its own), and this process writes them,
as each run ends, into the ``--runs`` folder and its record
(:mod:`factorgraph_nl.evaluation.resume`). Workers on other machines therefore need the
package and the corpus files, but no shared file system.

Dask is an optional dependency (``pip install 'factorgraph_nl[cluster]'``), imported only
when a scheduler is given.
"""

from __future__ import annotations

import contextlib
import re
import sys
import tempfile
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import FgnlError

__all__ = ["ClusterError", "EvaluationRun", "parse_scheduler", "run_evaluations"]

_ADDRESS = re.compile(r"^(?:(?:tcp|tls|ws|wss|inproc|ucx)://)?[A-Za-z0-9_.\-\[\]:]+:\d+$")
#: How long to wait for a scheduler to answer, and for its first worker.
CONNECT_TIMEOUT_S = 20.0


class ClusterError(FgnlError):
    """A scheduler that cannot be used: a bad address, no answer, no workers, no Dask.

    Examples
    --------
    >>> isinstance(ClusterError("no workers"), FgnlError)
    True
    """


def parse_scheduler(text: str) -> tuple[str, Any]:
    """``("local", N)`` for ``local:N``, else ``("address", ADDRESS)``.

    Raises ClusterError (one line) for anything else.

    Examples
    --------
    >>> parse_scheduler("local:2")
    ('local', 2)
    >>> parse_scheduler("tcp://127.0.0.1:8786")
    ('address', 'tcp://127.0.0.1:8786')
    >>> parse_scheduler("local:zero")
    Traceback (most recent call last):
    ...
    factorgraph_nl.evaluation.distributed.ClusterError: bad --scheduler 'local:zero'; ...
    """
    text = text.strip()
    if text.startswith("local"):
        count = text.partition(":")[2]
        if count.isdigit() and 1 <= int(count) <= 256:
            return "local", int(count)
    elif _ADDRESS.match(text):
        return "address", text
    raise ClusterError(
        "bad --scheduler",
        value=text,
        fix="give a scheduler address such as tcp://HOST:8786, or local:N (N workers here)",
    )


def _import_distributed() -> Any:
    try:
        import distributed
    except ImportError:
        raise ClusterError(
            "--scheduler needs Dask distributed, which is not installed",
            fix="pip install 'factorgraph_nl[cluster]', or drop --scheduler",
        ) from None
    return distributed


@contextlib.contextmanager
def _dask_backend(scheduler: str) -> Iterator[str]:
    """joblib's dask backend on the scheduler's client; yields a description of the cluster."""
    kind, value = parse_scheduler(scheduler)
    distributed = _import_distributed()
    import joblib

    with contextlib.ExitStack() as stack:
        if kind == "local":
            cluster = stack.enter_context(
                distributed.LocalCluster(
                    n_workers=value,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                    host="127.0.0.1",
                )
            )
            client = stack.enter_context(distributed.Client(cluster))
        else:
            try:
                client = stack.enter_context(
                    distributed.Client(value, timeout=f"{CONNECT_TIMEOUT_S}s")
                )
            except (OSError, TimeoutError) as err:
                raise ClusterError(
                    "cannot reach the scheduler",
                    value=value,
                    fix=f"start one there (dask scheduler), or give another address ({err})"[:160],
                ) from None
        try:
            client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
        except TimeoutError:
            raise ClusterError(
                "the scheduler has no workers",
                value=value,
                fix="start workers (dask worker ADDRESS), or use --scheduler local:N",
            ) from None
        workers = len(client.scheduler_info().get("workers", {}))
        stack.enter_context(joblib.parallel_config(backend="dask"))
        where = "a local cluster" if kind == "local" else client.scheduler.address
        yield f"{where} ({workers} worker{'s' if workers != 1 else ''})"


@dataclass(frozen=True)
class EvaluationRun:
    """One run of an evaluation: ``evaluate_entry(entry, **arguments)``.

    ``settings`` is what, besides the entry, the run's result depends on (it names its
    record, :func:`factorgraph_nl.evaluation.resume.run_key`).

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> run = EvaluationRun(load_corpus()[0], {"condition": "hand"})
    >>> run.settings == run.arguments
    True
    """

    entry: Any
    arguments: Mapping[str, Any] = field(default_factory=dict)

    @property
    def settings(self) -> dict[str, Any]:
        """The arguments that decide the result (all of them but where files go).

        Examples
        --------
        >>> EvaluationRun(None, {"backend": "beam"}).settings
        {'backend': 'beam'}
        """
        return {k: v for k, v in self.arguments.items() if k != "runs_dir"}


def _run_one(
    index: int, run: EvaluationRun, keep_files: bool, evaluate: Callable[..., dict[str, Any]]
) -> tuple[int, dict[str, Any], dict[str, bytes]]:
    """Run on a worker: the row, and the bytes of the files the run wrote."""
    if not keep_files:
        return index, evaluate(run.entry, **run.settings), {}
    with tempfile.TemporaryDirectory(prefix="fgnl-run-") as folder:
        row = evaluate(run.entry, **run.settings, runs_dir=folder)
        # Relative paths: a run's bag is a folder of files (``<id>.bag/...``).
        root = Path(folder)
        files = {
            p.relative_to(root).as_posix(): p.read_bytes()
            for p in sorted(root.rglob("*"))
            if p.is_file()
        }
    return index, row, files


@dataclass
class EvaluationResult:
    """The rows of an evaluation (in run order), how many came from records, and where.

    Examples
    --------
    >>> EvaluationResult([{}], resumed=1, where="1 process").resumed
    1
    """

    rows: list[dict[str, Any]]
    resumed: int = 0
    where: str = ""


def run_evaluations(
    runs: Sequence[EvaluationRun],
    evaluate: Callable[..., dict[str, Any]],
    *,
    n_jobs: int = 2,
    scheduler: str | None = None,
    runs_dir: str | None = None,
    progress: bool = True,
    desc: str = "evaluate",
    unit: str = "run",
) -> EvaluationResult:
    """``evaluate(run.entry, **run.arguments)`` for every run, locally or on ``scheduler``.

    ``evaluate`` is :func:`factorgraph_nl.evaluation.runner.evaluate_entry` (an importable
    function: the workers receive it by name); it takes ``runs_dir=FOLDER`` for its files.
    The runs execute over ``n_jobs`` local processes, or on the cluster of ``scheduler``.

    With ``runs_dir``, the runs recorded there already are not run again (their rows and
    files come from the records), and every run that finishes is recorded as it ends.

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> entry = load_corpus()[0]
    >>> from factorgraph_nl.evaluation.runner import evaluate_entry
    >>> result = run_evaluations([EvaluationRun(entry, {"demonstrators": False})],
    ...                          evaluate_entry, n_jobs=1, progress=False)  # doctest: +SKIP
    """
    from joblib import Parallel, delayed
    from tqdm import tqdm

    from factorgraph_nl.evaluation.resume import RunStore, run_key

    store = RunStore(runs_dir) if runs_dir is not None else None
    rows: list[dict[str, Any] | None] = [None] * len(runs)
    keys: dict[int, str] = {}
    pending: list[int] = []
    for index, run in enumerate(runs):
        if store is not None:
            keys[index] = run_key(run.entry, run.settings)
            record = store.get(keys[index])
            if record is not None:
                rows[index] = record["row"]
                store.restore_files(record)
                continue
        pending.append(index)
    resumed = len(runs) - len(pending)
    with contextlib.ExitStack() as stack:
        if scheduler is not None and not pending:
            where = "the records (nothing left to run)"
            workers = n_jobs
        elif scheduler is not None:
            where = stack.enter_context(_dask_backend(scheduler))
            workers = -1
        else:
            where = f"{n_jobs} process{'es' if n_jobs != 1 else ''}"
            workers = n_jobs
        bar = stack.enter_context(
            tqdm(
                total=len(runs),
                initial=resumed,
                desc=desc,
                unit=unit,
                file=sys.stderr,
                disable=not progress,
            )
        )
        if pending:
            parallel = Parallel(n_jobs=workers, return_as="generator_unordered", batch_size=1)
            jobs = (delayed(_run_one)(i, runs[i], store is not None, evaluate) for i in pending)
            for index, row, files in parallel(jobs):
                if store is not None:
                    store.write_files(files)
                    store.put(keys[index], row, files)
                rows[index] = row
                bar.update(1)
    return EvaluationResult([r for r in rows if r is not None], resumed=resumed, where=where)
