#!/usr/bin/python3
"""Check a tfsph frame series the way ParaView's XDMF reader resolves it.

Usage: check_frame.py DIRECTORY [--expect film=3,bulk=2]

Parses DIRECTORY/frames.xmf (xml.etree) and opens every referenced HDF5 dataset (h5py): each
must exist with the stated dimensions and number type; topology is Polyvertex with an explicit
connectivity 0..N-1; geometry is XYZ of shape (N, 3); attributes are Node-centred with a type
that fits their components; times increase. With --expect, each species must appear in that
many frames. Exits non-zero with a list of problems.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

NUMBER_TYPES = {("Float", 4): np.float32, ("Float", 8): np.float64, ("Int", 4): np.int32,
                ("Int", 8): np.int64, ("UInt", 8): np.uint64}
COMPONENTS = {"Scalar": 1, "Vector": 3, "Tensor6": 6, "Tensor": 9}


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    directory = argv[1]
    expected = {}
    if len(argv) == 4 and argv[2] == "--expect":
        expected = {k: int(v) for k, v in (item.split("=") for item in argv[3].split(","))}
    problems = []
    files = {}

    def dataset(item, where):
        """The h5py dataset a DataItem names, after checking its format, dimensions and type."""
        if item.get("Format") != "HDF":
            problems.append(f"{where}: DataItem format {item.get('Format')} is not HDF")
            return None
        file_name, _, path = item.text.strip().partition(":")
        full = os.path.join(directory, file_name)
        if full not in files:
            if not os.path.exists(full):
                problems.append(f"{where}: {file_name} does not exist")
                return None
            files[full] = h5py.File(full, "r")
        if path not in files[full]:
            problems.append(f"{where}: {file_name} has no dataset {path}")
            return None
        data = files[full][path]
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        if data.shape != dims:
            problems.append(f"{where}: {file_name}:{path} has shape {data.shape}, XDMF says {dims}")
        key = (item.get("NumberType", "Float"), int(item.get("Precision", "4")))
        if key not in NUMBER_TYPES:
            problems.append(f"{where}: unsupported NumberType/Precision {key}")
        elif data.dtype != NUMBER_TYPES[key]:
            problems.append(f"{where}: {file_name}:{path} is {data.dtype}, XDMF says {key}")
        return data

    xmf = os.path.join(directory, "frames.xmf")
    root = ET.parse(xmf).getroot()
    if root.tag != "Xdmf":
        problems.append(f"root element is {root.tag}, not Xdmf")
    domain = root.find("Domain")
    collections = domain.findall("Grid") if domain is not None else []
    if not collections:
        problems.append("no grids in the Domain")
    seen = {}
    for collection in collections:
        species = collection.get("Name")
        if collection.get("GridType") != "Collection" or collection.get("CollectionType") != "Temporal":
            problems.append(f"{species}: not a temporal collection")
        times = []
        grids = collection.findall("Grid")
        seen[species] = len(grids)
        for grid in grids:
            where = grid.get("Name")
            times.append(float(grid.find("Time").get("Value")))
            topology = grid.find("Topology")
            if topology is None or topology.get("TopologyType") != "Polyvertex":
                problems.append(f"{where}: topology is not Polyvertex")
                continue
            n = int(topology.get("NumberOfElements"))
            if topology.get("NodesPerElement") != "1":
                problems.append(f"{where}: NodesPerElement is not 1")
            items = topology.findall("DataItem")
            if len(items) != 1:
                problems.append(f"{where}: Polyvertex needs an explicit connectivity list")
            else:
                connectivity = dataset(items[0], where + " connectivity")
                if connectivity is not None and not np.array_equal(connectivity[()], np.arange(n)):
                    problems.append(f"{where}: connectivity is not 0..N-1")
            geometry = grid.find("Geometry")
            if geometry is None or geometry.get("GeometryType") != "XYZ":
                problems.append(f"{where}: geometry is not XYZ")
            else:
                positions = dataset(geometry.find("DataItem"), where + " geometry")
                if positions is not None and positions.shape != (n, 3):
                    problems.append(f"{where}: geometry shape {positions.shape} != ({n}, 3)")
            names = set()
            for attribute in grid.findall("Attribute"):
                name = attribute.get("Name")
                names.add(name)
                if attribute.get("Center") != "Node":
                    problems.append(f"{where}/{name}: not Node-centred")
                data = dataset(attribute.find("DataItem"), f"{where}/{name}")
                if data is None:
                    continue
                components = 1 if data.ndim == 1 else data.shape[1]
                kind = attribute.get("AttributeType")
                if data.shape[0] != n:
                    problems.append(f"{where}/{name}: {data.shape[0]} values for {n} points")
                if kind in COMPONENTS and COMPONENTS[kind] != components:
                    problems.append(f"{where}/{name}: {kind} with {components} components")
                if name == "id" and len(np.unique(data[()])) != n:
                    problems.append(f"{where}: ids are not unique")
            for required in ("id", "velocity"):
                if required not in names:
                    problems.append(f"{where}: attribute {required} missing")
        if times != sorted(times) or len(set(times)) != len(times):
            problems.append(f"{species}: times {times} do not increase")
    for species, count in expected.items():
        if seen.get(species, 0) != count:
            problems.append(f"{species}: {seen.get(species, 0)} frames listed, expected {count}")
    for f in files.values():
        f.close()
    if problems:
        print("check_frame: problems in", xmf)
        for p in problems:
            print("  -", p)
        return 1
    print(f"check_frame: {xmf} OK ({', '.join(f'{k}: {v} frames' for k, v in seen.items())})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
