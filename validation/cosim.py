"""A small co-simulation master on fmpy's FMU2Slave API.

`Slave` wraps one FMU instance with access by variable name; `package_dir()` finds the
packaged FMUs. Used by the validation scenarios (validation/run.py) and by the tests.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, defaultCallbacks, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)

ROOT = Path(__file__).resolve().parent.parent
_EXTRACTED: dict[tuple, tuple[object, str]] = {}
# Cache entries unused for this long are removed when a new one is made.
CACHE_KEEP_S = 2 * 86400.0


def package_dir() -> Path:
    return Path(os.environ.get("EPS_FMU_DIR", ROOT / "target" / "fmu"))


def fmu_path(model: str) -> Path:
    return package_dir() / f"{model}.fmu"


class FmuError(RuntimeError):
    """An FMU call failed or the FMU file is unusable."""


def cache_root() -> Path:
    """The folder for extracted FMUs, shared by every process and run of this user
    (`EPS_FMU_CACHE` overrides it)."""
    user = os.getuid() if hasattr(os, "getuid") else os.environ.get("USERNAME", "user")
    return Path(os.environ.get("EPS_FMU_CACHE", Path(tempfile.gettempdir()) / f"eps-fmu-cache-{user}"))


def cached_dir(key: str, fill) -> Path:
    """The cache folder named `key`, made once by `fill(folder)`.

    A folder is filled under a temporary name and renamed into place, so processes that race
    for it see either nothing or a complete folder. Keys name the content (a hash), so an entry
    never changes; entries unused for CACHE_KEEP_S are removed when a new one is made. No process
    leaves a folder of its own behind, which pool workers (ended by a signal, without their
    exit handlers) used to do with one temporary folder each."""
    root = cache_root()
    target = root / key
    if target.is_dir():
        os.utime(target)
        return target
    root.mkdir(parents=True, exist_ok=True)
    partial = Path(tempfile.mkdtemp(prefix=".partial-", dir=root))
    try:
        fill(partial)
        os.rename(partial, target)
    except OSError:
        shutil.rmtree(partial, ignore_errors=True)
        if not target.is_dir():  # not a lost race: a real failure
            raise
    except BaseException:
        shutil.rmtree(partial, ignore_errors=True)
        raise
    _prune(root, keep=target)
    return target


def _prune(root: Path, keep: Path) -> None:
    now = time.time()
    for entry in root.iterdir():
        try:
            unused = now - entry.stat().st_mtime
        except OSError:
            continue
        # a partial folder older than an hour belongs to a process that died while filling it
        limit = 3600.0 if entry.name.startswith(".partial-") else CACHE_KEEP_S
        if entry != keep and unused > limit:
            shutil.rmtree(entry, ignore_errors=True)


def _extracted(path: Path):
    try:
        st = path.stat()
    except OSError:
        raise FmuError(f"FMU not found: {path} (build it with `make fmus`)") from None
    key = (str(path.resolve()), st.st_mtime_ns, st.st_size)
    if key not in _EXTRACTED:
        if not path.is_file():
            raise FmuError(f"FMU not found: {path} (build it with `make fmus`)")
        try:
            md = read_model_description(str(path))
        except Exception as e:  # fmpy raises several types for a broken archive
            raise FmuError(f"cannot read {path}: {e}") from e
        digest = hashlib.sha256(path.read_bytes()).hexdigest()[:24]
        target = cached_dir(f"{path.stem}-{digest}", lambda d: extract(str(path), str(d)))
        _EXTRACTED[key] = (md, str(target))
    md, target = _EXTRACTED[key]
    if not Path(target).is_dir():  # pruned by another process after a long pause
        del _EXTRACTED[key]
        return _extracted(path)
    return md, target


def variable_names(model: str) -> set:
    md, _ = _extracted(fmu_path(model))
    return {v.name for v in md.modelVariables}


def cleanup():
    """Forgets this process's extracted FMUs; the cache folders stay for the next run."""
    _EXTRACTED.clear()


class Slave:
    """One initialised Co-Simulation instance, addressed by variable names."""

    def __init__(self, path: Path | str, name: str = "instance", start: dict | None = None,
                 callbacks=None):
        md, unzipdir = _extracted(Path(path))
        self.md = md
        self.variables = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=callbacks)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        if start:
            self.set(**start)
        self.fmu.exitInitializationMode()
        self.time = 0.0
        self._vr_cache: dict[tuple, list] = {}

    def _refs(self, names):
        key = tuple(names)
        if key not in self._vr_cache:
            try:
                self._vr_cache[key] = [self.variables[n].valueReference for n in names]
            except KeyError as e:
                raise FmuError(f"{self.md.modelName} has no variable {e}") from None
        return self._vr_cache[key]

    def set(self, **values):
        for name, value in values.items():
            v = self.variables.get(name)
            if v is None:
                raise FmuError(f"{self.md.modelName} has no variable {name}")
            if v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setReal([v.valueReference], [float(value)])

    def set_reals(self, names, values):
        self.fmu.setReal(self._refs(names), list(values))

    def get(self, *names):
        return self.fmu.getReal(self._refs(names))

    def get_integer(self, name):
        return self.fmu.getInteger([self.variables[name].valueReference])[0]

    def step(self, h: float):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def free(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


class MessageLog:
    """Host callbacks that record the FMU's log messages as (status, category, message)."""

    def __init__(self):
        self.messages: list[tuple[int, str, str]] = []

        def logger(_env, _name, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self._logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = defaultCallbacks.freeMemory

    def text(self) -> str:
        return "\n".join(m for _, _, m in self.messages)


def plant(start: dict | None = None, name: str = "plant") -> Slave:
    return Slave(fmu_path("EpsPlant"), name, start)


def observer(start: dict | None = None, name: str = "observer") -> Slave:
    return Slave(fmu_path("RackForceObserver"), name, start)
