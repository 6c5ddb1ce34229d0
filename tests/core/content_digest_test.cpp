// The content digest that ties a response table to the files it was built from
// (core/content_digest.hpp): FNV-1a 64 against its published test values, and a folder's digest
// moving with any file's bytes or name but not with where the folder is.
#include <gtest/gtest.h>

#include "core/content_digest.hpp"
#include "test_support.hpp"

namespace wk = workability;

TEST(ContentDigest, Fnv1a64MatchesItsReferenceValues) {
  // Fowler, Noll and Vo's reference: the empty string, "a" and "foobar".
  EXPECT_EQ(wk::fnv1a_hex(""), "cbf29ce484222325");
  EXPECT_EQ(wk::fnv1a_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(wk::fnv1a_hex("foobar"), "85944171f73967e8");
}

TEST(ContentDigest, AFolderDigestFollowsItsFilesNotItsPlace) {
  const auto a = wk::test::temporary_folder("digest_a"), b = wk::test::temporary_folder("digest_b");
  for (const auto& d : {a, b}) {
    wk::test::write_file(d / "vessel.toml", "name = \"x\"\n");
    wk::test::write_file(d / "sub" / "sections.csv", "x_m\n1\n");
  }
  EXPECT_EQ(wk::content_digest(a.string()), wk::content_digest(b.string()));
  wk::test::write_file(b / "sub" / "sections.csv", "x_m\n2\n");
  EXPECT_NE(wk::content_digest(a.string()), wk::content_digest(b.string()));
  wk::test::write_file(b / "sub" / "sections.csv", "x_m\n1\n");
  EXPECT_EQ(wk::content_digest(a.string()), wk::content_digest(b.string()));
  wk::test::write_file(b / "extra.txt", "");
  EXPECT_NE(wk::content_digest(a.string()), wk::content_digest(b.string()));  // a new file, even empty
  EXPECT_EQ(wk::content_digest((a / "vessel.toml").string()), wk::fnv1a_hex("name = \"x\"\n"));
  EXPECT_NE(wk::test::input_error_message([&] { (void)wk::content_digest((a / "absent").string()); }).find("neither a file nor a folder"),
            std::string::npos);
}
