// TubeTK vessel trees (io/TubeTree.h) from text written here as TubeTK
// writes them: a scene of two tubes, the child's points in scaled and
// turned object space, the parent's without PointDim (TubeTK's own column
// order), and the errors that name their line.
#include "TubeTree.h"

#include <gtest/gtest.h>

using namespace mrnav;

namespace {

const char* kScene = R"(ObjectType = Scene
NDims = 3
NObjects = 2
ObjectType = Tube
NDims = 3
ID = 1
ParentID = -1
TransformMatrix = 1 0 0 0 1 0 0 0 1
Offset = 0 0 0
ElementSpacing = 1 1 1
Root = True
NPoints = 3
Points =
0 0 0 2 0 0 0 0 0 0 1 0 0 1 0 0 1
0 0 10 2 0 0 0 0 0 0 1 0 0 1 0 0 1
0 0 20 1.5 0 0 0 0 0 0 1 0 0 1 0 0 1
ObjectType = Tube
NDims = 3
ID = 2
ParentID = 1
TransformMatrix = 0 -1 0 1 0 0 0 0 1
Offset = 5 5 5
ElementSpacing = 0.5 0.5 0.5
PointDim = id x y z r red green blue alpha
NPoints = 2
Points =
7 0 0 10 2 1 0 0 1
8 10 0 10 2 1 0 0 1
)";

} // namespace

TEST(TubeTree, TubesInWorldCoordinatesWithTheirParents)
{
  const std::vector<TubeTreeTube> tubes = parseTubeTree(kScene);
  ASSERT_EQ(tubes.size(), 2u);
  EXPECT_EQ(tubes[0].id, 1);
  EXPECT_EQ(tubes[0].parentId, -1);
  ASSERT_EQ(tubes[0].points.size(), 3u);
  EXPECT_TRUE(tubes[0].points[2].isApprox(Eigen::Vector3d(0, 0, 20)));
  EXPECT_DOUBLE_EQ(tubes[0].radii[2], 1.5);
  // The child: (x, y, z) = (0, 0, 10) and (10, 0, 10) halved, turned by the
  // row-major matrix (x, y) -> (-y, x), moved by (5, 5, 5); radius halved.
  EXPECT_EQ(tubes[1].parentId, 1);
  EXPECT_TRUE(tubes[1].points[0].isApprox(Eigen::Vector3d(5, 5, 10)));
  EXPECT_TRUE(tubes[1].points[1].isApprox(Eigen::Vector3d(5, 10, 10)));
  EXPECT_DOUBLE_EQ(tubes[1].radii[1], 1.0);
}

TEST(TubeTree, BadFilesNameTheirLine)
{
  const auto message = [](const std::string& text) {
    try {
      parseTubeTree(text);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("ObjectType = Scene\n"),
            "no tube of two points or more: not a TubeTK vessel tree");
  EXPECT_NE(message("ObjectType = Tube\nNPoints = 2\nPoints =\n0 0 0 1\n0 0 x 1\n")
              .find("line 5: a point value 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(message("ObjectType = Tube\nNPoints = 3\nPoints =\n0 0 0 1\n0 0 1 1\n")
              .find("3 points were announced, 2 follow"),
            std::string::npos);
  EXPECT_NE(message("ObjectType = Tube\nNPoints = 2\nPoints =\n0 0 0 1\n0 0 1\n")
              .find("line 5: 3 values, the point needs 4"),
            std::string::npos);
  EXPECT_NE(message("ObjectType = Tube\nPointDim = x y z\nNPoints = 2\nPoints =\n0 0 0\n0 0 1\n")
              .find("PointDim has no 'r' column"),
            std::string::npos);
  EXPECT_NE(message("ObjectType = Tube\nNPoints = 2\nPoints =\n0 0 0 1\n0 0 1 0\n")
              .find("line 5: the radius 0"),
            std::string::npos);
}
