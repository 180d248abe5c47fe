"""Python side of FreeFloatingServicer: co-simulation of the packaged FMUs and the pipelines of
the main job.

  ffs.cosim      fixed-step (Jacobi) master over fmpy FMU2Slave / FMU3Slave instances: Fmu, simulate, CosimError
  ffs.variables  FMI 2.0 names -> (value reference, index, type) for FMI 2.0 and 3.0 FMUs alike
  ffs.ssp        SSP systems: read_ssd, pack (.ssd + FMUs -> .ssp), System (an SSD run by ffs.cosim)
  ffs.libcosim   the same .ssp run by libcosim (libcosimpy)
  ffs.fmus       the packaged FMUs: paths, defaults from modelDescription.xml, fmpy.simulate_fmu runs
  ffs.rotations  quaternions, rotation matrices, Euler 321
  ffs.plotting   matplotlib helpers of the figures
  ffs.paper      the paper's scenarios and the §4.3 stiffness sweep (examples/paper_scenarios.py)
  ffs.mission    TumblingTarget -> FreeFloatingServicer (examples/mission_cosim.py)
  ffs.facility   the ground-facility twin (examples/facility_cosim.py)
  ffs.replay     the 3D replay of a run as one offline HTML page, and its film strip (docs/replay.md)

The campaign runner is the sibling package `ffs_campaign` (command `ffs-campaign`).
"""
