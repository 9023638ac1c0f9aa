# Stations: time series of displacement, velocity and stress at points of the body, and of slip, slip rate and
# tractions at points of a fault (stations.h5).
target_sources(fracas PRIVATE StationParameters.cpp StationPlacement.cpp StationRecorder.cpp StationModule.cpp
                              StationsFactory.cpp)
