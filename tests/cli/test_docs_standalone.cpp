// The docs stand alone: a clone of the repository has README.md and docs/, not
// the folder of reference material beside the checkout the project was built from.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;
namespace fs = std::filesystem;

TEST_CASE("docs: README and docs/ point at nothing outside the repository", "[cli][docs]") {
  std::vector<std::string> files{source_dir() + "/README.md"};
  for (const auto& e : fs::directory_iterator(source_dir() + "/docs"))
    if (e.path().extension() == ".md") files.push_back(e.path().string());
  REQUIRE(files.size() > 8);
  for (const auto& f : files) {
    const std::string text = file_contents(f);
    INFO(f);
    CHECK(text.find("../shared") == std::string::npos);
    CHECK(text.find("dcc-facts.md") == std::string::npos);   // now docs/dcc.md
    CHECK(text.find("openness-dcc.md") == std::string::npos);
  }
  // what they cite instead is there
  CHECK(fs::exists(source_dir() + "/docs/dcc.md"));
  CHECK(file_contents(source_dir() + "/docs/deml.md").find("## The equations") != std::string::npos);
}
