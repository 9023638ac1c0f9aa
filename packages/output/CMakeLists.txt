# Output: run directories, snapshots for ParaView (HDF5 + XDMF) and restart checkpoints.
target_sources(fracas PRIVATE
  AtomicFile.cpp
  Checkpoint.cpp
  CheckpointFiles.cpp
  FieldTransfer.cpp
  Hdf5Io.cpp
  SeriesFile.cpp
  ResultStamp.cpp
  ResultsWriter.cpp
  RunDirectory.cpp
  RunOnRoot.cpp
  SnapshotLayout.cpp
  XdmfDocument.cpp
)
