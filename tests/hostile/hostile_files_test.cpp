// Hostile input files (issue "hostile and unlucky input"): each case once
// hung, crashed after the work, or was silently read as something else.
// A YAML alias bomb, a device for a file, a second document, an empty
// file, hexadecimal numbers, tags, bytes that are not UTF-8.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "../common/input_error_of.h"
#include "core/text_file.h"
#include "scenarios/config/yaml_reader.h"

namespace golfdrive {
namespace {

using scenarios::Range;
using scenarios::YamlMap;
using testing_util::inputErrorOf;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Nine nested levels of nine aliases: 420 bytes that a walk of the tree
// visits 9^9 times. Refused in well under a second, naming the file.
TEST(HostileYaml, AliasBombIsRefusedAtOnce) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 9; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = inputErrorOf([&] { YamlMap::loadString(text, "bomb.yaml"); });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(has(e, "bomb.yaml:") && has(e, "aliases")) << e;
  EXPECT_LT(s, 2.0);  // it took 22.8 s before the node budget
}

TEST(HostileYaml, ASecondDocumentIsAnErrorNotDropped) {
  const std::string e = inputErrorOf([] { YamlMap::loadString("a: 1\n---\nb: 2\n", "two.yaml"); });
  EXPECT_TRUE(has(e, "two.yaml:") && has(e, "second YAML document")) << e;
}

TEST(HostileYaml, AnEmptyOrCommentOnlyFileIsAnError) {
  for (const char* text : {"", "# only a comment\n", "\n\n"}) {
    const std::string e = inputErrorOf([&] { YamlMap::loadString(text, "empty.yaml"); });
    EXPECT_TRUE(has(e, "empty.yaml:1:") && has(e, "holds no keys")) << e;
  }
  // An explicit empty mapping says "all defaults" on purpose.
  EXPECT_EQ(inputErrorOf([] { YamlMap::loadString("{}", "defaults.yaml").finish(); }), "no InputError");
}

TEST(HostileYaml, OnlyDecimalNumbersAreNumbers) {
  for (const char* v : {"0x1A", "inf", ".inf", "nan", "1e400", "0b11", "5_000", "1,5"}) {
    const std::string text = std::string("speed_mph: ") + v + "\n";
    const std::string e = inputErrorOf([&] {
      YamlMap::loadString(text, "n.yaml").number("speed_mph", Range{0, 1e6});
    });
    EXPECT_TRUE(has(e, "n.yaml:1: key 'speed_mph'") && has(e, "expected a number")) << v << ": " << e;
  }
  EXPECT_DOUBLE_EQ(YamlMap::loadString("v: -1.5e2\n", "n.yaml").number("v", Range{-1e3, 0}), -150.0);
}

TEST(HostileYaml, TagsAreRefusedNotIgnored) {
  const std::string e = inputErrorOf([] { YamlMap::loadString("length_in: !!str 12\n", "tag.yaml"); });
  EXPECT_TRUE(has(e, "tag.yaml:1:") && has(e, "tag")) << e;
}

TEST(HostileYaml, BytesThatAreNotUtf8NameTheLine) {
  const std::string e = inputErrorOf([] { YamlMap::loadString("a: 1\nname: caf\xe9\n", "latin1.yaml"); });
  EXPECT_TRUE(has(e, "latin1.yaml:2:") && has(e, "not UTF-8") && has(e, "0xE9")) << e;
  EXPECT_EQ(inputErrorOf([] { YamlMap::loadString("name: caf\xc3\xa9 \xe2\x82\xac\n", "u.yaml"); }),
            "no InputError");
}

TEST(HostileYaml, AHugeValueIsEchoedShortened) {
  const std::string big(1 << 20, 'x');
  const std::string e = inputErrorOf([&] {
    YamlMap::loadString("speed_mph: " + big + "\n", "big.yaml").number("speed_mph", Range{0, 1});
  });
  EXPECT_LT(e.size(), 400u);
  EXPECT_TRUE(has(e, "bytes)")) << e.substr(0, 300);
}

TEST(HostileFiles, OnlyRegularFilesAreRead) {
  for (const char* path : {"/dev/zero", "/tmp", "/dev/null"}) {
    const std::string e = inputErrorOf([&] { readInputFile(path, std::string(path) + ": cannot open"); });
    EXPECT_TRUE(has(e, path) && has(e, "not a regular file")) << e;
  }
}

TEST(HostileFiles, AnOversizedFileIsRefusedBeforeItIsRead) {
  const std::string path = ::testing::TempDir() + "/golfdrive_oversized.yaml";
  { std::ofstream(path) << std::string(4096, '#'); }
  const std::string e = inputErrorOf([&] { readInputFile(path, "x", 1024); });
  EXPECT_TRUE(has(e, path) && has(e, "an input file may hold")) << e;
  EXPECT_EQ(readInputFile(path, "x", 8192).size(), 4096u);
}

TEST(Utf8, WellFormedSequencesOnly) {
  EXPECT_FALSE(firstInvalidUtf8("plain ascii, \xc3\xa9, \xe2\x82\xac, \xf0\x9f\x8f\x8c"));
  EXPECT_EQ(firstInvalidUtf8("ab\xe9"), 2u);                  // Latin-1 é
  EXPECT_EQ(firstInvalidUtf8("\xc0\xaf"), 0u);                // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("\xed\xa0\x80"), 0u);            // a UTF-16 surrogate
  EXPECT_EQ(firstInvalidUtf8("x\xe2\x82"), 1u);               // cut short
  EXPECT_EQ(firstInvalidUtf8("\xf4\x90\x80\x80"), 0u);        // above U+10FFFF
  EXPECT_EQ(lineOfOffset("a\nb\nc", 4), 3);
}

}  // namespace
}  // namespace golfdrive

namespace golfdrive {
namespace {

// A node that aliases its own ancestor never ends a walk: it crashed every
// reader with a stack overflow (exit 139).
TEST(HostileYaml, AnAliasOfItsOwnAncestorIsRefused) {
  const std::string e = testing_util::inputErrorOf([] { scenarios::YamlMap::loadString("launch: &a [1, *a]\n", "loop.yaml"); });
  EXPECT_NE(e.find("loop.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("ancestor"), std::string::npos) << e;
}

}  // namespace
}  // namespace golfdrive
