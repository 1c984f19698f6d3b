"""The compiled array twin of the JSBSim flying wings (issue 39).

``Fleet(root, model, n, dt)`` reads a JSBSim aircraft folder as JSBSim does and flies ``n``
copies as arrays behind FGFDMExec's property names and units. The force models (function
algebra, tables, flight-control components, mass balance, brushless motor and propeller,
aerodynamic assembly) live in this package's ``xmlmodel``, ``functions``, ``propulsion``,
``massbalance`` and ``fleet``; the equations of motion (atmosphere, Earth, integration) in
``atmosphere``, ``earth`` and ``propagate``. See docs/array6dof.md.

This package must never import ``autopilot``, ``formation`` or ``experiments``; JSBSim itself is
imported only by the tests and the bench (it is the oracle, never a dependency of the twin).
"""

from fdm.array6dof.xmlmodel import UnsupportedElement, load_aircraft

__all__ = ["UnsupportedElement", "load_aircraft", "Fleet"]


def __getattr__(name):
    # Fleet pulls in numba and twin B's propagate: imported on first use, so that the parser
    # can be used (and refuse a file) without compiling anything.
    if name == "Fleet":
        from fdm.array6dof.fleet import Fleet
        return Fleet
    raise AttributeError(name)
