/* gbaram_apps — the hybrid map as a 3D scene, map.3Dscene: an
 * mrpt::opengl::COpenGLScene saved with MRPT serialization in a gzip file
 * (as COpenGLScene::saveToFile does), which SceneViewer3D opens. Its
 * "main" viewport holds five named objects:
 *   "grid"      CSetOfObjects: the occupancy grid
 *               (COccupancyGridMap2D::getVisualizationInto), at z = 0
 *   "path"      CSetOfLines: the trajectory, one segment per pair of
 *               consecutive poses (red)
 *   "links"     CSetOfLines: one segment per link of the topological map
 *   "places"    CSetOfObjects: one CSphere per place, named "place <id>",
 *               in id order (blue)
 *   "place_ids" CSetOfObjects: one CText per place, its id, above it
 * Building the scene does no I/O; writeMapScene writes it. */
#pragma once

#include <gbaram_apps/io/HybridMap.h>
#include <mrpt/opengl/COpenGLScene.h>

#include <string>

namespace gbaram_apps
{
/** The scene of `map` (see above). */
mrpt::opengl::COpenGLScene::Ptr mapScene(const HybridMap& map);

/** Writes mapScene(map) to `path` (gzip'ed MRPT serialization),
 * atomically. Throws std::runtime_error naming the path on failure. */
void writeMapScene(const std::string& path, const HybridMap& map);

}  // namespace gbaram_apps
