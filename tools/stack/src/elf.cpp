#include <cstring>

#include "stack/stack.hpp"

namespace rovernav::stack {

namespace {

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) {
    v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  }
  return v;
}

std::uint16_t u16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) |
                                    (static_cast<unsigned char>(b[at + 1]) << 8));
}

struct Section {
  std::uint32_t name, type, offset, size, link;
};

constexpr std::uint32_t kSymtab = 2;
constexpr unsigned kFunc = 2;

}  // namespace

bool read_elf(const std::string& path, const std::string& b, ElfImage* image, std::string* error) {
  const auto fail = [&](const std::string& problem) {
    *error = path + ": " + problem;
    return false;
  };
  if (b.size() < 52 || std::memcmp(b.data(),
                                   "\x7f"
                                   "ELF",
                                   4) != 0) {
    return fail("not an ELF file");
  }
  if (b[4] != 1 || b[5] != 1) {
    return fail("not a 32-bit little-endian ELF image (the tool reads Arm images)");
  }
  const std::uint32_t shoff = u32(b, 0x20);
  const std::uint16_t shentsize = u16(b, 0x2E);
  const std::uint16_t shnum = u16(b, 0x30);
  const std::uint16_t shstrndx = u16(b, 0x32);
  if (shentsize < 40 || shstrndx >= shnum ||
      static_cast<std::uint64_t>(shoff) + std::uint64_t{shnum} * shentsize > b.size()) {
    return fail("truncated or malformed section headers");
  }
  std::vector<Section> sections;
  for (std::uint16_t i = 0; i < shnum; ++i) {
    const std::size_t h = shoff + std::size_t{i} * shentsize;
    Section s{u32(b, h), u32(b, h + 4), u32(b, h + 16), u32(b, h + 20), u32(b, h + 24)};
    if (s.type != 8 && static_cast<std::uint64_t>(s.offset) + s.size > b.size()) {
      return fail("section " + std::to_string(i) + " lies outside the file");
    }
    sections.push_back(s);
  }
  const auto name_in = [&](const Section& strtab, std::uint32_t at) {
    if (at >= strtab.size) {
      return std::string();
    }
    const char* p = b.data() + strtab.offset + at;
    return std::string(p, strnlen(p, strtab.size - at));
  };
  const Section& shstr = sections[shstrndx];
  const Section* symtab = nullptr;
  const Section* vectors = nullptr;
  for (const Section& s : sections) {
    if (s.type == kSymtab) {
      symtab = &s;
    }
    if (name_in(shstr, s.name) == ".vectors") {
      vectors = &s;
    }
  }
  if (symtab == nullptr || symtab->link >= sections.size()) {
    return fail("no symbol table (stripped image?)");
  }
  const Section& strtab = sections[symtab->link];
  std::map<std::uint32_t, std::string> by_address;
  std::optional<std::uint32_t> top;
  std::optional<std::uint32_t> limit;
  for (std::uint32_t at = 16; at + 16 <= symtab->size; at += 16) {
    const std::size_t s = symtab->offset + at;
    const std::string name = name_in(strtab, u32(b, s));
    const std::uint32_t value = u32(b, s + 4);
    const unsigned type = static_cast<unsigned char>(b[s + 12]) & 0xFU;
    if (type == kFunc && !name.empty()) {
      image->functions[name] = value & ~1U;
      by_address.emplace(value & ~1U, name);
    } else if (name == "__stack_top") {
      top = value;
    } else if (name == "__stack_limit") {
      limit = value;
    }
  }
  if (top && limit && *top >= *limit) {
    image->stack_bytes = *top - *limit;
  }
  if (vectors != nullptr && vectors->type != 8) {
    for (std::uint32_t at = 4; at + 4 <= vectors->size; at += 4) {
      const std::uint32_t entry = u32(b, vectors->offset + at) & ~1U;
      if (entry == 0) {
        continue;
      }
      const auto it = by_address.find(entry);
      image->vectors.push_back(it == by_address.end() ? "?" + std::to_string(entry) : it->second);
    }
  }
  return true;
}

}  // namespace rovernav::stack
