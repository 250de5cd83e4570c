# Sourced by the FE2 restart tests: `job`, the fe2dem macro arguments of the quick bar of
# examples/fe2 (one 3D element, 4 steps of 500 DEM steps per increment) checkpointing every
# step, without VTU output. Needs $src, the source folder.
job=("$src/examples/fe2/bar.prm" --set "Material/RVE/Steps per increment=500"
     --set "Load stepping/End time=0.125" --set "Output/Checkpoint interval=1"
     --set "Output/VTU interval=0")
