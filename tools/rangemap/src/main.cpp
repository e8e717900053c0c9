// rovernav-rangemap: see `rovernav-rangemap --help`.
#include <iostream>

#include "rangemap_tool/rangemap_tool.hpp"

int main(int argc, char** argv) {
  return rovernav::rangemap_tool::run(argc, argv, std::cout, std::cerr);
}
