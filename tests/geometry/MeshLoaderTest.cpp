#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "common/geometry/MeshLoader.h"

namespace fs = std::filesystem;

namespace {

class MeshLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rmpd_mesh_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  /// The message of the std::runtime_error that loading `path` throws ("" if it throws none).
  static std::string loadError(const std::string& path) {
    try {
      rmpd::loadMesh(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// One triangle instanced by two nodes: one translated, one nested two levels deep, so that the
// transforms of the whole chain must be applied.
constexpr const char* kTwoNodes = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="a"><translate>10 0 0</translate><instance_geometry url="#tri"/></node>
      <node id="b"><translate>0 20 0</translate>
        <node id="c"><translate>0 0 5</translate><instance_geometry url="#tri"/></node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

TEST_F(MeshLoaderTest, ColladaNodeTransformsAreAppliedAndMeshesMerged) {
  const auto mesh = rmpd::loadMesh(write("two.dae", kTwoNodes));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_NO_THROW(mesh.validate("two.dae"));
  // Bounding box of the two placed copies: x in [0, 11], y in [0, 21], z in [0, 5].
  EXPECT_NEAR(mesh.boundsMin().x(), 0.0, 1e-9);
  EXPECT_NEAR(mesh.boundsMax().x(), 11.0, 1e-9);
  EXPECT_NEAR(mesh.boundsMin().y(), 0.0, 1e-9);
  EXPECT_NEAR(mesh.boundsMax().y(), 21.0, 1e-9);
  EXPECT_NEAR(mesh.boundsMin().z(), 0.0, 1e-9);
  EXPECT_NEAR(mesh.boundsMax().z(), 5.0, 1e-9);
  bool nested = false;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    if (std::abs(a.z() - 5.0) < 1e-9) {
      nested = true;
      for (int k = 0; k < 3; ++k) EXPECT_GE(mesh.vertices[t[k]].y(), 20.0 - 1e-9);
    }
  }
  EXPECT_TRUE(nested) << "the nested node's translation (0 20 5 in all) was not applied";
}

TEST_F(MeshLoaderTest, ObjQuadsAreTriangulated) {
  // A unit cube of six quads.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const auto mesh = rmpd::loadMesh(write("cube.obj", obj));
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR((mesh.boundsMax() - mesh.boundsMin()).norm(), std::sqrt(3.0), 1e-9);
}

TEST_F(MeshLoaderTest, AsciiStlLoads) {
  const std::string stl =
      "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 2 0 0\n   vertex 0 3 0\n"
      "  endloop\n endfacet\nendsolid t\n";
  const auto mesh = rmpd::loadMesh(write("tri.stl", stl));
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_NEAR(mesh.boundsMax().y(), 3.0, 1e-9);
}

TEST_F(MeshLoaderTest, MissingFileNamesTheFile) {
  const std::string path = (dir_ / "no_such_mesh.dae").string();
  const std::string message = loadError(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST_F(MeshLoaderTest, DirectoryIsNotAMesh) {
  const std::string message = loadError(dir_.string());
  EXPECT_NE(message.find(dir_.string()), std::string::npos) << message;
}

TEST_F(MeshLoaderTest, CorruptFilesNameTheFile) {
  for (const auto& [name, bytes] :
       {std::pair<std::string, std::string>{"corrupt.dae", "<COLLADA><library_geometries"},
        {"garbage.dae", "this is not a mesh at all\n"},
        {"truncated.stl", std::string("\0\0\0\0binary stl header that ends early", 38)},
        {"empty.obj", ""},
        {"words.obj", "hello world\nnot an obj\n"}}) {
    const std::string path = write(name, bytes);
    const std::string message = loadError(path);
    EXPECT_FALSE(message.empty()) << name << " loaded without error";
    EXPECT_NE(message.find(path), std::string::npos) << name << ": " << message;
  }
}

TEST_F(MeshLoaderTest, CentroidIsTheMeanOfTheVertices) {
  rmpd::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 4, 0}, {2, 4, 8}};
  mesh.triangles = {{0, 1, 2}, {1, 2, 3}};
  const Eigen::Vector3d c = rmpd::vertexCentroid(mesh);
  EXPECT_NEAR(c.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 2.0, 1e-12);
  EXPECT_NEAR(c.z(), 2.0, 1e-12);
}

TEST_F(MeshLoaderTest, SharedOmplAppMeshLoads) {
  const fs::path path = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D" / "Twistycool_env.dae";
  if (!fs::exists(path)) GTEST_SKIP() << "shared OMPL.app data not found at " << path;
  const auto mesh = rmpd::loadMesh(path.string());
  EXPECT_EQ(mesh.triangles.size(), 176u);
  // Its bounding box is the volume of Twistycool's neighbour Easy.cfg (same environment).
  EXPECT_NEAR(mesh.boundsMin().x(), 14.4604, 1e-3);
  EXPECT_NEAR(mesh.boundsMax().z(), -72.8551, 1e-3);
}

}  // namespace
