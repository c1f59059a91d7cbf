# PUMA with nearest-neighbour data association ("NN" in PUMA's Table II): configs/puma.yaml
# with one stage changed - each scan point is paired with the nearest vertex of the local
# mesh and its vertex normal (nearest_neighbor) instead of the first ray-cast hit (ray_cast).
# Like every baseline here it registers every point (normals.vertex_map: none);
# ablations/association_nearest_neighbor.yaml, which Table II runs, keeps puma.yaml's vertex
# map and changes the association only.
base: ../puma.yaml
normals: {vertex_map: none}
registration:
  association: {type: nearest_neighbor, max_distance: 1.0}
