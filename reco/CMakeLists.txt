# The reconstruction: data preparation, tracking (compiled once per backend), the steps after it,
# the fit, and the pipeline of one event.
velobench_backend_sources(tracking_backends reco/backends/TrackingBackend-inl.h)
add_library(velobench_reco
  Clustering.cpp
  ExtensionHitSharing.cpp
  Gec.cpp
  OverlapSeeding.cpp
  Pipeline.cpp
  TrackingParameters.cpp
  SeedAcceptance.cpp
  SearchByPair.cpp
  SharedHitSeeding.cpp
  TrackingBackend.cpp
  TrackingContainers.cpp
  TrackMerging.cpp
  ${tracking_backends}
)
add_library(velobench::reco ALIAS velobench_reco)
velobench_layer(velobench_reco reco DEPENDS kernels events)
