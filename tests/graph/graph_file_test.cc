#include "ggk/graph/graph_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/graph/dimacs.h"
#include "ggk/graph/matrix_market.h"
#include "testing/graph_oracles.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

TEST(GraphFile, RoundTripsAreExact) {
  testing::TemporaryFolder folder;
  Rng rng(8);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Arc> arcs = testing::RandomArcs({50, 200, true, 20, false}, rng);
    for (Arc& a : arcs) a.weight = a.weight * 0.1 + rng.UniformDouble() * 1e-7;  // full mantissas
    const Graph graph = Graph::Directed(50, arcs);
    for (const char* name : {"g.gr", "g.mtx"}) {
      WriteGraphFile(graph, folder.File(name));
      EXPECT_EQ(ReadGraphFile(folder.File(name)), graph) << name;
    }
  }
}

TEST(MatrixMarket, ReadsPatternIntegerAndSymmetricFiles) {
  testing::TemporaryFolder folder;
  const Graph pattern = ReadMatrixMarket(folder.Write(
      "p.mtx", "%%MatrixMarket matrix coordinate pattern general\n% comment\n\n3 3 2\n1 2\n3 1\n"));
  EXPECT_EQ(pattern, Graph::Directed(3, {{0, 1, 1.0}, {2, 0, 1.0}}));
  const Graph symmetric = ReadMatrixMarket(folder.Write(
      "s.mtx", "%%MatrixMarket matrix coordinate integer symmetric\n3 3 3\n2 1 4\n3 2 0\n2 2 9\n"));
  EXPECT_EQ(symmetric, Graph::Undirected(3, {{1, 0, 4.0}, {2, 1, 0.0}}));
}

ParseError ReadFailure(const std::string& name, const std::string& text) {
  testing::TemporaryFolder folder;
  const std::string path = folder.Write(name, text);
  try {
    ReadGraphFile(path);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "no ParseError for " << name << ":\n" << text;
  return ParseError("", 0, 0, "");
}

TEST(MatrixMarket, BadInputNamesLineAndRule) {
  const std::string header = "%%MatrixMarket matrix coordinate real general\n";
  ParseError e = ReadFailure("a.mtx", "%%MatrixMarket matrix array real general\n2 2\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.reason(), HasSubstr("'coordinate'"));
  EXPECT_THAT(ReadFailure("a.mtx", "hello\n").reason(), HasSubstr("banner"));
  EXPECT_THAT(ReadFailure("a.mtx", "").reason(), HasSubstr("empty"));
  EXPECT_THAT(ReadFailure("a.mtx", "%%MatrixMarket matrix coordinate complex general\n").reason(),
              HasSubstr("field 'complex'"));
  EXPECT_THAT(ReadFailure("a.mtx", "%%MatrixMarket matrix coordinate real hermitian\n").reason(),
              HasSubstr("symmetry 'hermitian'"));
  EXPECT_THAT(ReadFailure("a.mtx", header + "2 3 1\n1 2 1\n").reason(), HasSubstr("square"));
  EXPECT_THAT(ReadFailure("a.mtx", header + "2 2\n").reason(), HasSubstr("size line has 2 fields"));
  EXPECT_THAT(ReadFailure("a.mtx", header).reason(), HasSubstr("size line"));
  e = ReadFailure("a.mtx", header + "3 3 2\n1 2 1.5\n4 1 2\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 1);
  EXPECT_THAT(e.reason(), HasSubstr("row 4 is outside [1, 3]"));
  e = ReadFailure("a.mtx", header + "3 3 2\n1 2 1.5\n2 1 -2\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 5);
  EXPECT_THAT(e.reason(), HasSubstr("weight -2 is negative"));
  EXPECT_THAT(ReadFailure("a.mtx", header + "3 3 1\n1 2 x\n").reason(),
              HasSubstr("weight 'x' is not a number"));
  EXPECT_THAT(ReadFailure("a.mtx", header + "3 3 1\n1 2 inf\n").reason(), HasSubstr("not finite"));
  EXPECT_THAT(ReadFailure("a.mtx", header + "3 3 1\n1 2\n").reason(),
              HasSubstr("entry has 2 fields"));
  EXPECT_THAT(ReadFailure("a.mtx", header + "3 3 1\n1 2 1\n2 3 1\n").reason(),
              HasSubstr("more entries than the 1"));
  e = ReadFailure("a.mtx", header + "3 3 3\n1 2 1\n2 3 1\n");
  EXPECT_THAT(e.reason(),
              HasSubstr("truncated file: the size line declares 3 entries but 2 were found"));
  EXPECT_THAT(
      ReadFailure("a.mtx", "%%MatrixMarket matrix coordinate integer general\n2 2 1\n1 2 1.5\n")
          .reason(),
      HasSubstr("not an integer"));
}

TEST(Dimacs, ReadsCommentsProblemAndArcs) {
  testing::TemporaryFolder folder;
  const Graph g = ReadDimacs(
      folder.Write("g.gr", "c a comment\np sp 3 3\nc another\na 1 2 7\na 2 3 0\n\na 3 1 2.5\n"));
  EXPECT_EQ(g, Graph::Directed(3, {{0, 1, 7.0}, {1, 2, 0.0}, {2, 0, 2.5}}));
}

TEST(Dimacs, BadInputNamesLineAndRule) {
  ParseError e = ReadFailure("g.gr", "c x\na 1 2 3\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.reason(), HasSubstr("arc line before the problem line"));
  EXPECT_THAT(ReadFailure("g.gr", "p max 3 1\n").reason(), HasSubstr("p sp <nodes> <arcs>"));
  EXPECT_THAT(ReadFailure("g.gr", "p sp x 1\n").reason(), HasSubstr("node count 'x'"));
  EXPECT_THAT(ReadFailure("g.gr", "p sp 3 1\np sp 3 1\n").reason(),
              HasSubstr("second problem line"));
  EXPECT_THAT(ReadFailure("g.gr", "c only comments\n").reason(), HasSubstr("no problem line"));
  e = ReadFailure("g.gr", "p sp 3 2\na 1 2 3\nx 1 2\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.reason(), HasSubstr("unknown line type 'x'"));
  e = ReadFailure("g.gr", "p sp 3 2\na 1 2 3\na 1 0 3\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 5);
  EXPECT_THAT(e.reason(), HasSubstr("head 0 is outside [1, 3]"));
  e = ReadFailure("g.gr", "p sp 3 2\na 1 2 3\na 1 3 -1\n");
  EXPECT_EQ(e.column(), 7);
  EXPECT_THAT(e.reason(), HasSubstr("negative"));
  EXPECT_THAT(ReadFailure("g.gr", "p sp 3 1\na 1 2 abc\n").reason(),
              HasSubstr("'abc' is not a number"));
  EXPECT_THAT(ReadFailure("g.gr", "p sp 3 1\na 1 2\n").reason(),
              HasSubstr("arc line has 3 fields"));
  EXPECT_THAT(ReadFailure("g.gr", "p sp 3 3\na 1 2 3\n").reason(),
              HasSubstr("truncated file: line 1 declares 3 arcs but 1 were found"));
  EXPECT_THAT(ReadFailure("g.gr", "p sp 3 1\na 1 2 3\na 2 3 1\n").reason(),
              HasSubstr("more arcs than the 1"));
}

TEST(GraphFile, MissingFileAndUnknownExtension) {
  EXPECT_THAT(ReadFailure("x.gr", "").reason(), HasSubstr("no problem line"));
  try {
    ReadGraphFile("/nonexistent/g.mtx");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/g.mtx: cannot open"));
  }
  EXPECT_THROW(ReadGraphFile("graph.txt"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
