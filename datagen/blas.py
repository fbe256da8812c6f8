"""The BLAS kernels that a dataset's labels depend on, pinned so that a rebuild repeats them.

numpy's OpenBLAS picks its kernels by CPU at load time (``Haswell`` on an AMD EPYC, ``SkylakeX``
on an AVX-512 Xeon), and they sum in different orders, so the same command on two CPUs gives
rows that differ in their last bits (on v4's category 9: features by up to 1.1e-16, objectives
by 1.1e-14 relative) and other ``labels_sha256``. :func:`pin` sets ``OPENBLAS_CORETYPE`` to
the kernels v4 was labelled with before numpy loads, where the CPU can run them; worker
processes follow the process that started them. Units and shards record the kernels their rows
were computed with (``UnitResult.blas_kernel``, ``dyncontact.blas_kernel``). Importing the
``datagen`` package calls :func:`pin`, so this module imports nothing that loads numpy.
"""

from __future__ import annotations

import os
import sys
from functools import cache
from pathlib import Path

#: the OpenBLAS core type dataset v4 was labelled with (numpy's OpenBLAS on an AVX-512 Xeon)
PINNED_CORETYPE = "SkylakeX"
ENV = "OPENBLAS_CORETYPE"
#: the CPU flags SkylakeX kernels need (a Xeon Phi has avx512f without the rest)
AVX512_FLAGS = ("avx512f", "avx512bw", "avx512dq", "avx512vl")
#: set to 1 to keep the environment's OPENBLAS_CORETYPE (rows then may differ in their last bits)
KEEP = "DYNCONTACT_KEEP_BLAS"
#: set by the process that decided, so that the processes it starts follow its kernels
DECIDED = "DYNCONTACT_BLAS_DECIDED"


def cpu_has_avx512(cpuinfo: Path = Path("/proc/cpuinfo")) -> bool:
    """Whether the CPU has the AVX-512 subsets OpenBLAS's SkylakeX kernels use
    (:data:`AVX512_FLAGS`); False where there is no /proc/cpuinfo."""
    try:
        text = cpuinfo.read_text()
    except OSError:
        return False
    for line in text.splitlines():
        if line.startswith("flags"):
            return set(AVX512_FLAGS) <= set(line.split())
    return False


def pin(environ: dict | None = None, cpuinfo: Path = Path("/proc/cpuinfo")) -> str | None:
    """Pin OpenBLAS to :data:`PINNED_CORETYPE` for this process and its children.

    The first process that imports datagen decides, and marks the decision (:data:`DECIDED`), so
    that the worker processes it starts run its kernels whatever they import first. It pins only
    before numpy is imported (a process whose OpenBLAS is loaded keeps its kernels) and only
    where the CPU has AVX-512. It replaces an ``OPENBLAS_CORETYPE`` already in the environment
    (some machines set one for every program; these machines set ``Haswell``), unless
    ``DYNCONTACT_KEEP_BLAS=1`` keeps it.

    Returns:
        The core type the environment asks for afterwards, or None where it asks for none.
    """
    env = os.environ if environ is None else environ
    if not env.get(DECIDED):
        keep = env.get(KEEP, "") not in ("", "0")
        if not keep and "numpy" not in sys.modules and cpu_has_avx512(cpuinfo):
            env[ENV] = PINNED_CORETYPE
        env[DECIDED] = "1"
    return env.get(ENV) or None


@cache
def kernel() -> str:
    """The kernels numpy's BLAS runs in this process (threadpoolctl's ``architecture``, e.g.
    ``SkylakeX``, ``Haswell``), or ``unknown``."""
    try:
        import numpy  # noqa: F401  (loads its BLAS, which threadpoolctl then reports)
        from threadpoolctl import threadpool_info
    except ImportError:
        return "unknown"
    archs = sorted(
        {str(i.get("architecture")) for i in threadpool_info() if i.get("user_api") == "blas"}
    )
    return ",".join(archs) or "unknown"
