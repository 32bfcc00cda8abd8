"""Reads a run's ParaView series with VTK itself: run.pvd's data sets, each particles_NNNN.vtp and
walls_NNNN.vtp through vtkXMLPolyDataReader. Checks the point counts against result.json, the
arrays and their components, the walls' meshes and the times. Exit 0 when all hold."""
import json
import pathlib
import sys
import xml.etree.ElementTree as ElementTree

import vtk

run = pathlib.Path(sys.argv[1])
interval = float(sys.argv[2])
result = json.loads((run / "result.json").read_text())
problems = []

datasets = ElementTree.parse(run / "run.pvd").getroot().find("Collection").findall("DataSet")
times = sorted({float(d.get("timestep")) for d in datasets})
if len(datasets) != 2 * len(times):
    problems.append(f"run.pvd: {len(datasets)} data sets for {len(times)} times, expected a particles and a walls file each")
expected_times = [k * interval for k in range(len(times))]
if any(abs(t - e) > result["dt_s"] * 1.0001 for t, e in zip(times, expected_times)):
    problems.append(f"times {times} are not the first steps at or after {expected_times}")
if times[-1] + interval <= result["simulated_s"] + 1e-12:
    problems.append(f"the last snapshot at {times[-1]} s misses one before the end at {result['simulated_s']} s")

for d in datasets:
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(run / d.get("file")))
    reader.Update()
    data = reader.GetOutput()
    name = d.get("file")
    if d.get("part") == "0":
        if data.GetNumberOfPoints() != result["spheres"]:
            problems.append(f"{name}: {data.GetNumberOfPoints()} points, result.json has {result['spheres']} spheres")
        if data.GetNumberOfVerts() != result["spheres"]:
            problems.append(f"{name}: {data.GetNumberOfVerts()} vertices")
        arrays = {"radius": 1, "velocity": 3, "angular_velocity": 3, "body": 1, "material": 1}
        for array, components in arrays.items():
            a = data.GetPointData().GetArray(array)
            if a is None or a.GetNumberOfComponents() != components or a.GetNumberOfTuples() != result["spheres"]:
                problems.append(f"{name}: array {array} missing or misshapen")
        radius = data.GetPointData().GetArray("radius")
        if radius is not None and abs(radius.GetRange()[1] - 0.0038) > 1e-12:
            problems.append(f"{name}: radius range {radius.GetRange()}")
        bounds = data.GetBounds()
        if not bounds[2] > 0.0:
            problems.append(f"{name}: a sphere centre at or below the floor: bounds {bounds}")
    else:
        # The floor patch and the tube's 64 facets.
        if data.GetNumberOfPolys() != 65:
            problems.append(f"{name}: {data.GetNumberOfPolys()} polygons, expected 1 floor + 64 tube facets")
        walls = data.GetCellData().GetArray("wall")
        if walls is None or walls.GetRange() != (0.0, 1.0):
            problems.append(f"{name}: the wall array is missing or wrong")

# The tube lifts: its lowest point rises from one snapshot to the last.
def tube_bottom(file):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(run / file))
    reader.Update()
    points = reader.GetOutput().GetPoints()
    return min(points.GetPoint(k)[1] for k in range(4, points.GetNumberOfPoints()))

walls = [d.get("file") for d in datasets if d.get("part") == "1"]
if not tube_bottom(walls[-1]) > tube_bottom(walls[0]):
    problems.append("the tube does not rise from the first walls file to the last")

for p in problems:
    print("vtk-check:", p)
print(f"vtk-check: {len(datasets)} files at {len(times)} times read by VTK {vtk.vtkVersion.GetVTKVersion()}: "
      + ("passed" if not problems else f"{len(problems)} problems"))
sys.exit(1 if problems else 0)
