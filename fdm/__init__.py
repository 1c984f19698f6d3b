"""Flight dynamics models: the aircraft themselves.

Owns the kinematic unicycle fleet (eq. 1 of the paper), the JSBSim 6-DOF wing and the Earth they fly
over (``fdm.earth``: g and WGS84, defined once; the autopilot takes g from there).
Everything here is in SI units and the local ENU frame. Nothing in ``fdm`` imports
``autopilot``, ``formation`` or ``experiments``: arrows run one way.
"""
