"""ParaView.Composite: composite input through the proxies.

GroupDatasets of two SullivanVortex sources (one vortex; two vortices on other
bounds and dimensions) -> RateOfStrainTensor -> TensorInvariants keeps the
composite structure (two image blocks, their names) with the new arrays in
each block, and each block equals the filters applied to that source alone
(through the `tensorscope` package). Done for both GroupDatasets output types
(vtkMultiBlockDataSet and vtkPartitionedDataSetCollection)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import tspv  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

import tensorscope  # noqa: E402

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.Composite")

one = SullivanVortex(Dimensions=[12, 11, 10])
two = SullivanVortex(Dimensions=[9, 10, 11], TwoVortices=1, VortexCenter=[-2.0, 0.0],
                     Bounds=[-5.0, 5.0, -3.0, 3.0, 0.0, 2.0])
for s in (one, two):
    s.UpdatePipeline()


def direct(dims, two_vortices, bounds=None):
    src = tensorscope.vtkSullivanVortexSource()
    src.SetDimensions(*dims)
    if two_vortices:
        src.SetTwoVortices(True)
        src.SetVortexCenter(-2.0, 0.0)
    if bounds:
        src.SetBounds(*bounds)
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputConnection(src.GetOutputPort())
    inv = tensorscope.vtkTensorInvariants()
    inv.SetInputConnection(ros.GetOutputPort())
    inv.Update()
    return inv.GetOutput()


expected = [direct([12, 11, 10], False), direct([9, 10, 11], True, [-5.0, 5.0, -3.0, 3.0, 0.0, 2.0])]
NEW_ARRAYS = ["RateOfStrain", "Vorticity", "Divergence", "Eigenvalues", "Mode", "TensorClass"]


def leaves(data):
    """The non-composite leaves in traversal order, with their names."""
    out = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(data.NAME()) if it.HasCurrentMetaData() else None
        out.append((name, it.GetCurrentDataObject()))
        it.GoToNextItem()
    return out


for output_type in ("vtkMultiBlockDataSet", "vtkPartitionedDataSetCollection"):
    group = GroupDatasets(Input=[one, two])
    group.OutputType = output_type
    group.BlockNames = ["OneVortex", "TwoVortices"]
    group.UpdatePipeline()
    ros = RateOfStrainTensor(group)
    ros.Vectors = ["POINTS", "Velocity"]
    ros.UpdatePipeline()
    inv = TensorInvariants(ros)
    inv.Tensors = ["POINTS", "RateOfStrain"]
    inv.UpdatePipeline()

    for stage, proxy in (("RateOfStrainTensor", ros), ("TensorInvariants", inv)):
        data = proxy.GetClientSideObject().GetOutputDataObject(0)
        label = "%s / %s" % (output_type, stage)
        T.check(data is not None and data.IsA(output_type),
                "%s: output is %s" % (label, data.GetClassName() if data else None))
        blocks = leaves(data)
        T.check(len(blocks) == 2, "%s: %d leaves, expected 2" % (label, len(blocks)))
        names = [n for n, _ in blocks]
        print("%s: %s, leaves %s" % (label, data.GetClassName(),
                                     [(n, b.GetClassName(), b.GetNumberOfPoints()) for n, b in blocks]))
        if output_type == "vtkMultiBlockDataSet":
            T.check(data.GetNumberOfBlocks() == 2, "%s: %d blocks" % (label, data.GetNumberOfBlocks()))
            T.check(names == ["OneVortex", "TwoVortices"], "%s: block names %s" % (label, names))
        else:
            T.check(data.GetNumberOfPartitionedDataSets() == 2,
                    "%s: %d partitioned data sets" % (label, data.GetNumberOfPartitionedDataSets()))
        wanted = NEW_ARRAYS[:3] if stage == "RateOfStrainTensor" else NEW_ARRAYS
        for (name, block), ref in zip(blocks, expected):
            T.check(block.IsA("vtkImageData") and block.GetNumberOfPoints() == ref.GetNumberOfPoints(),
                    "%s: block %s is %s with %d points" % (label, name, block.GetClassName(),
                                                           block.GetNumberOfPoints()))
            for a in wanted:
                got = tspv.point_array(block, a)
                want = tspv.point_array(ref, a)
                if not T.check(got is not None and got.shape == want.shape,
                               "%s: block %s has no array %s" % (label, name, a)):
                    continue
                rel = tspv.relative_difference(got, want)
                T.check(rel <= 1e-12, "%s: block %s, %s differs by %.3g" % (label, name, a, rel))

    # Fetch brings the same structure to the client. (ParaView 5.11's default
    # Fetch merges composite data with vtkMultiBlockDataGroupFilter, which
    # refuses a vtkPartitionedDataSetCollection; fetch process 0's data then.)
    if output_type == "vtkMultiBlockDataSet":
        fetched = tspv.fetch(inv)
    else:
        fetched = servermanager.Fetch(inv, 0)
    T.check(fetched.IsA("vtkCompositeDataSet") and len(leaves(fetched)) == 2,
            "%s: servermanager.Fetch gives %s with %d leaves"
            % (output_type, fetched.GetClassName(), len(leaves(fetched))))
    for name, block in leaves(fetched):
        T.check(block.GetPointData().GetArray("Mode") is not None,
                "%s: fetched block %s has no Mode" % (output_type, name))
    Delete(inv)
    Delete(ros)
    Delete(group)

T.finish()
