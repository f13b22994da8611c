// fbchart blocks: the block registry, as a list, one type, or the whole reference.
#include <fmt/format.h>

#include <iostream>

#include "engine/registry.hpp"
#include "engine/text.hpp"
#include "runtime/io/block_docs.hpp"
#include "runtime/cli/command.hpp"

namespace fbc {

namespace {

int blocks(const std::string& type, bool markdown, std::ostream& out, std::ostream& err) {
  if (markdown) {
    out << block_reference_markdown();
    return kExitOk;
  }
  if (type.empty()) {
    out << block_list_text();
    return kExitOk;
  }
  if (const BlockType* t = BlockRegistry::global().find(type)) {
    out << block_text(*t);
    return kExitOk;
  }
  const auto near = BlockRegistry::global().nearest(type);
  std::vector<std::string_view> v(near.begin(), near.end());
  err << fmt::format("error: no block type '{}'{}\n", type, v.empty() ? "" : "; nearest: " + join_quoted(v));
  return kExitInvalid;
}

struct BlocksArgs {
  std::string type;
  bool markdown = false;
};

const CommandRegistration reg{{"blocks", "list block types, or describe one", 30, [](Options& cmd) {
                                 auto a = std::make_shared<BlocksArgs>();
                                 cmd.add_option("type", a->type, "block type, e.g. PIC");
                                 cmd.add_flag("--markdown", a->markdown,
                                              "the whole block reference as Markdown (docs/blocks.md)");
                                 return [a] { return blocks(a->type, a->markdown, std::cout, std::cerr); };
                               }}};

}  // namespace
}  // namespace fbc
