"""The TwinFlume report generator (run by reports/twinflume_report.py, `twinflume report`).

Modules, one purpose each:
  htmlpage          HTML helpers: escaping, number format, PNG embedding, the page frame, the sweep header
  runs              choosing runs (completed, finest, labels) and solver styles
  readers           the sweep's files: metrics.json, CSV series, scene files
  reference_data    the shared laboratory data (NTHMP BP05 gauges) through the C++ path rule
  snapshots         snapshots.h5 (core/output/snapshot_writer.hpp)
  scene_geometry    bed, still level, walls, obstacles and snapshot times from the scene file
  tables            tables of every page: provenance, assumed values, every number of a run (generic)
  tables_regular    regular-wave tables (issue 5 targets, gauge measures, convergence, cost)
  figures_regular   regular-wave figures (finest run against theory, convergence, cost)
  page_regular      the regular-wave page
  measures          numbers of the transient pages: the resolution sensitivity
  breaking          the first overturning of the front in the snapshots
  figures_series    gauge series at every resolution with the reference, probe pressure series
  figures_fields    particle / mesh pictures coloured by speed and pressure
  picture_choice    the moments and zoom window of those pictures
  page_transient    the page of the solitary, composite-beach and focused-impact benchmarks
  stability_map     the index's map of every run's status by scene, solver and dx
  page_index        index.html
  mesh_census       a PFEM mesh's area, boundary loops and oversized triangles (scripts/pfem-mesh-census)
"""
