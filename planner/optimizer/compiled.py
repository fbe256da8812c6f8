"""Compiled NLP solvers: CasADi's jit through the system C compiler, cached on disk.

CasADi evaluates an SX function in its virtual machine; compiled, the same expression graph runs
as straight-line C, which shortens the NLP functions' share of a fatrop transition solve
(objective, constraints, their Jacobian and the Lagrangian Hessian), but compiling takes seconds
per NLP (docs/optimizer.md). So a compiled solver is serialized with a link to its library
(``jit_serialize: link``) and loaded by every later process as fast as it is built from its
expressions.

A cache entry is ``<key>.casadi`` (the serialized solver), the library it links by its absolute
path, ``nlp_<key>_<pid>_<tag>.so`` (a moved cache compiles again), and ``<key>.lock`` (empty),
which makes processes that meet the same NLP at once take turns.
The key is a hash of everything the solver is made of: the CasADi version, the plugin, its
options, the compiler, its flags and the serialized NLP expressions. A change to the formulation
or the options gives a new key, so a stale entry is never loaded.

Answers are unchanged: without floating-point contraction (``-ffp-contract=off``, the default
flags) the compiled code performs the virtual machine's operations in the same order, and the
solves are bit for bit the same (tests/test_compiled.py). That needs a compiler whose defaults
keep IEEE semantics, as gcc's and clang's do (not one that defaults to fast math).
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import shlex
import shutil
import subprocess
import tempfile
import uuid
import warnings
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import casadi as ca

from planner.errors import CompileWarning

__all__ = ["CACHE_ENV", "DEFAULT_FLAGS", "CompileCache", "CompileWarning", "compile_cache"]

#: ``-O2`` without fused multiply-adds: the compiled code rounds as CasADi's virtual machine does.
DEFAULT_FLAGS = ("-O2", "-ffp-contract=off")
#: Where compiled solvers are kept unless ``DYNCONTACT_JIT_CACHE`` or a directory is given.
CACHE_ENV = "DYNCONTACT_JIT_CACHE"


def default_directory() -> Path:
    """``$DYNCONTACT_JIT_CACHE``, else ``$XDG_CACHE_HOME/dyncontact/casadi-jit`` (default
    ``~/.cache``)."""
    env = os.environ.get(CACHE_ENV)
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "dyncontact" / "casadi-jit"


@lru_cache(maxsize=8)
def compiler_version(compiler: str) -> str | None:
    """The first line of ``compiler --version`` (``compiler`` may carry arguments, e.g.
    ``ccache gcc``), or None where there is no such compiler."""
    try:
        argv = shlex.split(compiler)
        path = shutil.which(argv[0]) if argv else None
        if path is None:
            return None
        out = subprocess.run(
            [path, *argv[1:], "--version"], capture_output=True, text=True, timeout=30
        )
    except (OSError, ValueError, subprocess.SubprocessError):  # ValueError: bad quoting, decoding
        return None
    return (out.stdout.splitlines() or [""])[0].strip() if out.returncode == 0 else None


def _plain_json(value: Any) -> Any:
    """json.dumps' fallback for the cache key: a CasADi Function by its serialization; any
    other object that JSON cannot write is refused (its repr may name a memory address)."""
    if isinstance(value, ca.Function):
        return value.serialize()
    raise TypeError(f"option value {value!r} has no stable form for a cache key")


@dataclass
class CompileCache:
    """Builds nlpsol solvers with their functions compiled, and keeps them on disk.

    Attributes:
        directory: where serialized compiled solvers are kept (None: ``default_directory()``).
        compiler: the C compiler command (``$CC``, else ``gcc``).
        flags: its flags.
        stats: counts of ``compiled``, ``loaded`` and ``uncompiled`` builds in this process.
    """

    directory: Path | None = None
    compiler: str = field(default_factory=lambda: os.environ.get("CC", "gcc"))
    flags: tuple[str, ...] = DEFAULT_FLAGS
    stats: dict[str, int] = field(
        default_factory=lambda: {"compiled": 0, "loaded": 0, "uncompiled": 0}
    )

    def __post_init__(self) -> None:
        self.directory = Path(self.directory) if self.directory else default_directory()
        self.flags = tuple(str(f) for f in self.flags)
        self._warned = False

    def key(self, name: str, plugin: str, nlp: dict, opts: dict[str, Any]) -> str:
        """The hex digest naming a solver's cache entry (see the module docstring).

        Args:
            name: the nlpsol's name.
            plugin: its plugin ("fatrop", "ipopt").
            nlp: the symbolic NLP (``x``, ``p``, ``f``, ``g``).
            opts: its nlpsol options.

        Raises:
            TypeError: an option value with no stable form (see ``_plain_json``).
        """
        fn = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]])
        h = hashlib.sha256()
        head = [ca.__version__, name, plugin, self.compiler, compiler_version(self.compiler)]
        for part in (*head, list(self.flags), opts):
            h.update(json.dumps(part, sort_keys=True, default=_plain_json).encode())
        h.update(fn.serialize().encode())
        return h.hexdigest()

    def path(self, key: str) -> Path:
        """The cache file of ``key``."""
        return self.directory / f"{key[:32]}.casadi"

    def nlpsol(self, name: str, plugin: str, nlp: dict, opts: dict[str, Any]) -> ca.Function:
        """``ca.nlpsol(name, plugin, nlp, opts)`` with its functions compiled: loaded from the
        cache, else compiled and stored. Processes that meet the same NLP at once take turns
        (a lock file per entry), so it is compiled once. Where there is no compiler, the cache
        cannot be used, or compiling fails, the solver is built uncompiled with a
        ``CompileWarning`` (once per cache); nothing here raises.

        Args:
            name: the nlpsol's name.
            plugin: its plugin ("fatrop", "ipopt").
            nlp: the symbolic NLP (``x``, ``p``, ``f``, ``g``).
            opts: its nlpsol options (without jit options).
        """
        if compiler_version(self.compiler) is None:
            return self._uncompiled(name, plugin, nlp, opts, f"no C compiler {self.compiler!r}")
        try:
            path = self.path(self.key(name, plugin, nlp, opts))
            self.directory.mkdir(parents=True, exist_ok=True)
            with open(path.with_suffix(".lock"), "a") as lock:
                fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
                solver = self._load(path)
                if solver is None:
                    solver = self._compile(name, plugin, nlp, opts, path)
            return solver
        except (OSError, RuntimeError, TypeError) as exc:  # no cache, a compiler error
            return self._uncompiled(name, plugin, nlp, opts, f"compiling failed: {exc}")

    def _load(self, path: Path) -> ca.Function | None:
        """The cached solver at ``path``, or None where there is none or it cannot be loaded (a
        truncated entry, or a library that is not where the entry links it: a cache is tied to
        its directory, and a moved one compiles again)."""
        if not path.exists():
            return None
        try:
            solver = ca.Function.load(str(path))
        except RuntimeError as exc:
            self._warn(f"cache entry {path} not loaded ({exc}); compiling it again")
            return None
        self.stats["loaded"] += 1
        return solver

    def _compile(
        self, name: str, plugin: str, nlp: dict, opts: dict[str, Any], path: Path
    ) -> ca.Function:
        """Compile into the cache directory and store the solver at ``path``.

        The stored solver links its library (``jit_serialize: link``), which stays in the
        directory under a name of its own: a process compiling the same NLP at the same time
        writes another library, and ``path`` is replaced atomically by one of the two."""
        stem = f"nlp_{path.stem}_{os.getpid()}_{uuid.uuid4().hex[:8]}"  # a C identifier
        jit = {
            "jit": True,
            "compiler": "shell",
            "jit_name": stem,
            "jit_temp_suffix": False,
            "jit_cleanup": False,
            "jit_serialize": "link",
            "jit_options": {
                "directory": str(self.directory),
                "name": stem,
                "temp_suffix": False,
                "cleanup": False,
                "compiler": self.compiler,
                "linker": self.compiler,
                "flags": list(self.flags),
                "verbose": False,
            },
        }
        try:
            solver = ca.nlpsol(name, plugin, nlp, {**opts, **jit})
        finally:
            # the generated source (CasADi 3.8 writes it to the working directory) and object
            for f in (
                Path(f"{stem}.c"),
                self.directory / f"{stem}.c",
                self.directory / f"{stem}.o",
            ):
                f.unlink(missing_ok=True)
        self._store(solver, path)
        self.stats["compiled"] += 1
        return solver

    def _store(self, solver: ca.Function, path: Path) -> None:
        """Save ``solver`` at ``path`` atomically (a concurrent reader sees all of it or
        nothing); where it cannot, warn and keep it in this process only."""
        tmp = None
        try:
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".part")
            os.close(fd)
            solver.save(tmp)
            os.replace(tmp, path)
        except (OSError, RuntimeError) as exc:
            if tmp is not None:
                Path(tmp).unlink(missing_ok=True)
            self._warn(f"could not store {path} ({exc}); this process keeps its compiled solver")

    def _uncompiled(
        self, name: str, plugin: str, nlp: dict, opts: dict[str, Any], why: str
    ) -> ca.Function:
        """The solver built from its expressions, after a ``CompileWarning`` saying ``why``."""
        self._warn(f"{why}; building {name!r} uncompiled (same answers, slower)")
        self.stats["uncompiled"] += 1
        return ca.nlpsol(name, plugin, nlp, opts)

    def _warn(self, message: str) -> None:
        if not self._warned:
            warnings.warn(message, CompileWarning, stacklevel=3)
            self._warned = True


def compile_cache(spec: bool | str | os.PathLike | None) -> CompileCache | None:
    """The ``CompileCache`` of an optimizer's ``jit`` setting (see OptimizerConfig.jit).

    Args:
        spec: False or None (no compilation), True (the default directory) or a directory.
    """
    if spec is None or spec is False:
        return None
    return CompileCache(directory=None if spec is True else Path(spec).expanduser().resolve())
