"""dsem from Python: the CCNBD, Brazilian and UCS tests of bonded sphero-polyhedra.

    import dsem
    scene = dsem.ccnbd(beta=30, material="brisbane-tuff", particles=800)
    summary = scene.run(until_load=2000)        # newtons
    h = scene.history()                         # dict of NumPy arrays
    scene.save("b30.xml.gz")                    # dsem run b30.xml.gz goes on from it

Keyword arguments are the command's flags with '_' for '-', in the flags'
units (SI numbers, or text with a unit: beta=30, until_load="2kN",
notch_half_length="24mm"); True gives a switch. Bad input raises ValueError
with the command's own message.

Views and copies: Scene.positions, velocities, angular_velocities and
orientations (x, y, z, w) are read-only views into the scene's bodies, valid
while the scene lives; bonds(), contacts() and history() return copies.
"""
from ._dsem import Engine, Scene, engine_types, load, _RunRequest
from . import _dsem

__all__ = ["ccnbd", "brazilian", "ucs", "load", "Scene", "Engine", "engine_types"]


def _flags(kwargs):
    args = []
    for key, value in kwargs.items():
        flag = "--" + key.replace("_", "-")
        if value is True:
            args.append(flag)
        elif value is False or value is None:
            raise ValueError(f"{flag}: a switch is given as True, or left out")
        else:
            args += [flag, str(value)]
    return args


def ccnbd(**kwargs):
    """The scene of `dsem ccnbd` with these flags (beta=..., material=..., particles=...)."""
    return _dsem.build("ccnbd", _flags(kwargs))


def brazilian(**kwargs):
    """The scene of `dsem brazilian` with these flags."""
    return _dsem.build("brazilian", _flags(kwargs))


def ucs(**kwargs):
    """The scene of `dsem ucs` with these flags."""
    return _dsem.build("ucs", _flags(kwargs))


def _run(self, until_load=None, until_failure=False, steps=None, callback=None, every=1000, out=None,
         vtk=False, pictures=False, quiet=True):
    """Runs the scene with the command line's own driver and stop rules.

    until_load: stop at this load (N); until_failure: run to failure (the
    load below half its peak); neither: the scene's own setting. steps: stop
    after this many more steps. callback(scene) is called every `every` steps
    and stops the run by returning True. out: a folder for the run's files
    (history.csv, cracks.csv, summary.json, final.bin; VTK frames with
    vtk=True, pictures with pictures=True); without it nothing is written.
    Returns the run's summary (summary.json) as a dict, with exit_status.
    Ctrl-C stops the run between two steps and raises KeyboardInterrupt; the
    scene stays valid and saveable.
    """
    request = _RunRequest()
    if isinstance(until_load, str):
        raise ValueError("until_load: a number of newtons (2000), not text")
    request.until_load = None if until_load is None else float(until_load)
    request.until_failure = bool(until_failure)
    request.steps = None if steps is None else int(steps)
    request.callback = callback
    request.every = int(every)
    request.out = "" if out is None else str(out)
    request.vtk = bool(vtk)
    request.pictures = bool(pictures)
    request.quiet = bool(quiet)
    return self._run(request)


Scene.run = _run
