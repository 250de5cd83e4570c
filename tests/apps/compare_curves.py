#!/usr/bin/python3
"""compare_curves.py DIR_A DIR_B: passes when two `fe2dem curves` runs wrote the same numbers
(every curves_*.csv byte for byte, every dataset and attribute of curves.h5 exactly), e.g. one
on 1 MPI rank and one on 2."""
import filecmp
import glob
import os
import sys

import h5py
import numpy


def same(x, y):
    x, y = numpy.asarray(x), numpy.asarray(y)
    if x.dtype.kind in "fc":
        return x.shape == y.shape and numpy.array_equal(x, y, equal_nan=True)
    return x.shape == y.shape and numpy.array_equal(x, y)


def items(path):
    out = {}
    with h5py.File(path, "r") as f:
        out["/"] = dict(f.attrs)

        def visit(name, obj):
            out[name] = obj[()] if isinstance(obj, h5py.Dataset) else None
            out[name + "@"] = dict(obj.attrs)

        f.visititems(visit)
    return out


a, b = sys.argv[1], sys.argv[2]
csvs = sorted(os.path.basename(p) for p in glob.glob(os.path.join(a, "curves_*.csv")))
assert csvs, "no curves_*.csv in " + a
assert csvs == sorted(os.path.basename(p) for p in glob.glob(os.path.join(b, "curves_*.csv")))
for name in csvs:
    assert filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False), name + " differs"
ia, ib = items(os.path.join(a, "curves.h5")), items(os.path.join(b, "curves.h5"))
assert ia.keys() == ib.keys(), set(ia) ^ set(ib)
for key, value in ia.items():
    other = ib[key]
    if isinstance(value, numpy.ndarray):
        assert same(value, other), key
    elif isinstance(value, dict):
        assert value.keys() == other.keys(), key
        for k in value:
            assert same(value[k], other[k]), key + " " + k
print("identical: %d CSV files, %d HDF5 objects" % (len(csvs), len(ia)))
