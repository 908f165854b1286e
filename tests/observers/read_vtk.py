#!/usr/bin/python3
"""Reads a run's VTK files back with VTK itself (Debian's python3-vtk9), an
independent reader, and prints what they hold as JSON: the collections'
times and, per frame, the counts, the arrays and their ranges.
Usage: read_vtk.py RESULTS_DIR"""
import json
import sys
import xml.etree.ElementTree as ET

import vtk

folder = sys.argv[1]
out = {}
for what in ("discs", "bonds", "tools"):
    frames = []
    for dataset in ET.parse(f"{folder}/{what}.pvd").getroot().iter("DataSet"):
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(f"{folder}/{dataset.get('file')}")
        reader.Update()
        data = reader.GetOutput()
        arrays = {}
        for attributes in (data.GetPointData(), data.GetCellData()):
            for i in range(attributes.GetNumberOfArrays()):
                array = attributes.GetArray(i)
                arrays[array.GetName()] = {"tuples": array.GetNumberOfTuples(),
                                           "components": array.GetNumberOfComponents(),
                                           "range": list(array.GetRange(-1 if array.GetNumberOfComponents() > 1 else 0)),
                                           "sum": sum(array.GetTuple(k)[0] for k in range(array.GetNumberOfTuples()))}
        frames.append({"time_s": float(dataset.get("timestep")), "points": data.GetNumberOfPoints(),
                       "verts": data.GetNumberOfVerts(), "lines": data.GetNumberOfLines(),
                       "polys": data.GetNumberOfPolys(), "bounds": list(data.GetBounds()), "arrays": arrays})
    out[what] = frames
print(json.dumps(out))
