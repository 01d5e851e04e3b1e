# Sources of engine/world/: assimp world loading, lights, walkers, collision triangles.
target_sources(minav_engine PRIVATE
  person_mesh.cpp
  subdivide.cpp
  walker.cpp
  world_loader.cpp)
target_link_libraries(minav_engine PRIVATE assimp::assimp)
