// A main() for fuzz targets built without libFuzzer: runs every file of a corpus directory,
// then N deterministic mutations of them, through LLVMFuzzerTestOneInput.
//   usage: fuzz_<name> CORPUS_DIR [ITERATIONS=10000] [SEED=1]
// Deterministic (seeded xorshift) so a failure in CI reproduces with the same arguments.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr std::size_t max_input = 1 << 16;  // keeps a run fast: inputs grow by insertion

class XorShift {
 public:
  explicit XorShift(std::uint64_t seed) : s_(seed == 0 ? 0x9e3779b97f4a7c15ULL : seed) {}
  std::uint64_t next() {
    s_ ^= s_ << 13U;
    s_ ^= s_ >> 7U;
    s_ ^= s_ << 17U;
    return s_;
  }
  /// Uniform enough in [0, n) for n > 0.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t s_;
};

void run(const Bytes& b) { LLVMFuzzerTestOneInput(b.data(), b.size()); }

// Bytes the formats care about, so insertions hit separators, digits and terrain characters.
constexpr char interesting[] = "\n\r\t .-0123456789@GOSTW#eE+xmapversion";

std::uint8_t random_byte(XorShift& rng) {
  if (rng.below(2) == 0) return static_cast<std::uint8_t>(interesting[rng.below(sizeof interesting - 1)]);
  return static_cast<std::uint8_t>(rng.next());
}

void mutate(Bytes& b, const std::vector<Bytes>& corpus, XorShift& rng) {
  const std::size_t ops = 1 + rng.below(4);
  for (std::size_t i = 0; i < ops; ++i) {
    switch (rng.below(6)) {
      case 0:  // flip one bit
        if (!b.empty()) b[rng.below(b.size())] ^= static_cast<std::uint8_t>(1U << rng.below(8));
        break;
      case 1:  // overwrite a byte
        if (!b.empty()) b[rng.below(b.size())] = random_byte(rng);
        break;
      case 2: {  // insert a few bytes
        const std::size_t n = 1 + rng.below(8);
        const auto at = static_cast<std::ptrdiff_t>(rng.below(b.size() + 1));
        Bytes ins(n);
        for (auto& c : ins) c = random_byte(rng);
        b.insert(b.begin() + at, ins.begin(), ins.end());
        break;
      }
      case 3: {  // delete a range
        if (b.empty()) break;
        const std::size_t at = rng.below(b.size());
        const std::size_t n = 1 + rng.below(std::min<std::size_t>(16, b.size() - at));
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
        break;
      }
      case 4: {  // splice: our prefix, another file's suffix
        const Bytes& other = corpus[rng.below(corpus.size())];
        const std::size_t cut = rng.below(b.size() + 1);
        const std::size_t from = rng.below(other.size() + 1);
        b.resize(cut);
        b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
        break;
      }
      default:  // truncate
        b.resize(rng.below(b.size() + 1));
        break;
    }
  }
  if (b.size() > max_input) b.resize(max_input);
}

bool parse_count(const char* s, std::uint64_t& out) {
  char* end = nullptr;
  out = std::strtoull(s, &end, 10);
  return end != s && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t iterations = 10000;
  std::uint64_t seed = 1;
  if (argc < 2 || argc > 4 || (argc > 2 && !parse_count(argv[2], iterations)) ||
      (argc > 3 && !parse_count(argv[3], seed))) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR [ITERATIONS] [SEED]\n", argv[0]);
    return 2;
  }
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(argv[1], ec)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  if (ec || files.empty()) {
    std::fprintf(stderr, "%s: no corpus files in %s\n", argv[0], argv[1]);
    return 2;
  }
  std::sort(files.begin(), files.end());  // directory order varies; the run must not

  std::vector<Bytes> corpus;
  for (const auto& p : files) {
    std::ifstream in(p, std::ios::binary);
    corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    run(corpus.back());
  }
  XorShift rng(seed);
  for (std::uint64_t i = 0; i < iterations; ++i) {
    Bytes b = corpus[rng.below(corpus.size())];
    mutate(b, corpus, rng);
    run(b);
  }
  std::printf("%s: ran %zu corpus files and %llu mutations (%llu inputs), seed %llu\n", argv[0], corpus.size(),
              static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(iterations + corpus.size()),
              static_cast<unsigned long long>(seed));
  return 0;
}
