# Turns scenes/data/airsim-map-road-graph.json into a C++ source holding it as a string.
file(READ ${INPUT} json)
file(WRITE ${OUTPUT} "namespace mapsim { extern const char* const kReferenceRoadGraphJson; const char* const kReferenceRoadGraphJson = R\"mapsimjson(${json})mapsimjson\"; }\n")
