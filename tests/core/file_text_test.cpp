// core::FileText (the mapped input file) against core::read_file: the same bytes for a regular
// file, an empty one and a pipe, and the same refusals, word for word.
#include "core/file_text.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace fs = std::filesystem;
using optiline::core::FileText;
using optiline::core::InputError;

namespace file_text_test {

fs::path scratch(const std::string& name) {
  fs::path dir = fs::path(OPTILINE_TEST_OUT) / "file_text";
  fs::create_directories(dir);
  return dir / name;
}

/** The message of the InputError `f` throws ("" when it throws none). */
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FileText, MapsARegularFileAsItsBytes) {
  // Every byte value, line endings of each kind, a NUL, and a length off any page boundary.
  std::string bytes = "AXXX\r\nHFDTE160722\rB1000004600000N00800000EA0150001550\n";
  for (int i = 0; i < 5000; ++i) bytes += static_cast<char>(i % 256);
  const fs::path p = scratch("bytes.igc");
  optiline::core::write_file_atomic(p, bytes);
  const FileText text(p, bytes.size());
  EXPECT_EQ(text.text(), bytes);
  EXPECT_EQ(text.text(), optiline::core::read_file(p, bytes.size()));
}

TEST(FileText, ReadsAnEmptyFileAndAPipe) {
  const fs::path empty = scratch("empty.igc");
  optiline::core::write_file_atomic(empty, "");
  EXPECT_EQ(FileText(empty, 10).text(), "");
  // A pipe has no size to map: it is read to its end.
  const fs::path fifo = scratch("pipe.igc");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string sent(200000, 'B');
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << sent; });
  const FileText piped(fifo, 1 << 20);
  writer.join();
  EXPECT_EQ(piped.text(), sent);
}

TEST(FileText, RefusesAsReadFileDoes) {
  const fs::path big = scratch("big.igc");
  optiline::core::write_file_atomic(big, std::string(100, 'x'));
  EXPECT_EQ(FileText(big, 100).text().size(), 100u);
  for (const auto& [p, l] :
       {std::pair{big, std::size_t{99}}, std::pair{big.parent_path(), std::size_t{1000}},
        std::pair{scratch("nope.igc"), std::size_t{1000}}}) {
    const fs::path path = p;  // a lambda may not capture a structured binding (clang 14)
    const std::size_t limit = l;
    const std::string want = refusal([&] { optiline::core::read_file(path, limit); });
    ASSERT_FALSE(want.empty()) << path;
    EXPECT_EQ(refusal([&] { FileText t(path, limit); }), want);
    EXPECT_NE(want.find(path.filename().string()), std::string::npos) << want;
  }
}

}  // namespace file_text_test
