"""Robotics outputs of a finished run: ``run.mcap`` (Foxglove), ``run.rrd`` (Rerun),
``run.mp4`` (video).  See docs/outputs.md.

The writers need the ``exports`` extra (``pip install "uavgent[exports]"``); each is imported
only when its format is asked for.
"""

from __future__ import annotations

from collections.abc import Iterable
from enum import StrEnum
from pathlib import Path

from uavgent.run.export.rundata import ExportError, RunData, load_run

__all__ = ["ExportError", "ExportFormat", "RunData", "export_run", "load_run", "parse_formats"]


class ExportFormat(StrEnum):
    """An output format; ``ALL`` stands for every other one."""

    MCAP = "mcap"
    RERUN = "rerun"
    MP4 = "mp4"
    ALL = "all"

    @property
    def filename(self) -> str:
        return {"mcap": "run.mcap", "rerun": "run.rrd", "mp4": "run.mp4"}[self.value]


_NEEDS = {
    ExportFormat.MCAP: ("foxglove", "foxglove-sdk"),
    ExportFormat.RERUN: ("rerun", "rerun-sdk"),
    ExportFormat.MP4: ("matplotlib", "matplotlib"),
}


def parse_formats(values: Iterable[str]) -> tuple[ExportFormat, ...]:
    """The formats named by ``values`` (comma-separated allowed; ``all`` expands), in the
    order mcap, rerun, mp4.

    Raises
    ------
    ExportError
        An unknown name (the message lists the valid ones).
    """
    wanted: set[ExportFormat] = set()
    for value in values:
        for name in str(value).split(","):
            name = name.strip().lower()
            try:
                fmt = ExportFormat(name)
            except ValueError:
                valid = ", ".join(f.value for f in ExportFormat)
                raise ExportError(f"unknown export format {name!r}; valid: {valid}") from None
            wanted |= set(ExportFormat) - {ExportFormat.ALL} if fmt is ExportFormat.ALL else {fmt}
    if not wanted:
        raise ExportError("no export format given")
    return tuple(f for f in ExportFormat if f in wanted)


def _require(fmt: ExportFormat) -> None:
    import importlib.util

    module, package = _NEEDS[fmt]
    if importlib.util.find_spec(module) is None:
        raise ExportError(f"{fmt.value} export needs {package}: pip install 'uavgent[exports]'")
    if fmt is ExportFormat.MP4:
        from uavgent.run.export.video import find_ffmpeg

        find_ffmpeg()


def export_run(
    run_dir: str | Path, formats: Iterable[ExportFormat], out: str | Path | None = None
) -> list[Path]:
    """Write the run in ``run_dir`` in each of ``formats`` to ``out`` (default: ``run_dir``).

    Returns the written paths.  Raises :class:`ExportError` (one line) for a missing or
    unreadable run directory or a missing extra.
    """
    fmts = [f for f in formats if f is not ExportFormat.ALL]
    for fmt in fmts:
        _require(fmt)
    run = load_run(run_dir)
    dest = Path(out) if out is not None else run.path
    dest.mkdir(parents=True, exist_ok=True)
    written = []
    for fmt in fmts:
        target = dest / fmt.filename
        if fmt is ExportFormat.MCAP:
            from uavgent.run.export.mcap import write_mcap

            written.append(write_mcap(run, target))
        elif fmt is ExportFormat.RERUN:
            from uavgent.run.export.rerun import write_rrd

            written.append(write_rrd(run, target))
        else:
            from uavgent.run.export.video import write_mp4

            written.append(write_mp4(run, target))
    return written
