# Module 'config' (rotorsim_config): the boundary. YAML, CSV and mesh files -> the checked option structs
# and data values of the physics modules (the only place files meet physics).
target_link_libraries(rotorsim_config PRIVATE yaml-cpp fmt::fmt assimp::assimp)
