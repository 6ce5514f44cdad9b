#include "deflate.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "mapsim/common/error.hpp"

namespace mapsim {

namespace {

constexpr int kLitLenSymbols = 286, kDistSymbols = 30, kCodeLengthSymbols = 19;
constexpr int kEndOfBlock = 256;
constexpr size_t kMinMatch = 4, kMaxMatch = 258;
// Input bytes a block covers: its tokens (two bytes each) stay in L2, and a block's Huffman codes follow
// the image's regions (sky, street) more closely than one code for the whole image.
constexpr size_t kBlockInput = size_t{1} << 17;

constexpr uint64_t kLow7 = 0x7f7f7f7f7f7f7f7fULL;

uint64_t load64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}
uint32_t load32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// RFC 1951, 3.2.5: the length and distance codes' bases and extra bits.
constexpr std::array<uint16_t, 29> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                                  15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                                  67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<uint8_t, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                  2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<uint16_t, 30> kDistBase = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<uint8_t, 30> kDistExtra = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                                6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// RFC 1951, 3.2.7: the order in which the code length code's lengths are sent.
constexpr std::array<uint8_t, 19> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                      11, 4,  12, 3, 13, 2, 14, 1, 15};

struct LengthCode {
  uint8_t code;  // 0..28: litlen symbol 257 + code
  uint8_t extra_bits;
  uint8_t extra;
};

// Each match length's code: the last code whose range holds it (258 is code 28's alone).
const std::array<LengthCode, kMaxMatch + 1>& length_codes() {
  static const std::array<LengthCode, kMaxMatch + 1> table = [] {
    std::array<LengthCode, kMaxMatch + 1> t{};
    for (size_t c = 0; c < kLengthBase.size(); ++c)
      for (size_t len = kLengthBase[c];
           len < kLengthBase[c] + (size_t{1} << kLengthExtra[c]) && len <= kMaxMatch; ++len)
        t[len] = {static_cast<uint8_t>(c), kLengthExtra[c], static_cast<uint8_t>(len - kLengthBase[c])};
    return t;
  }();
  return table;
}

// Bits written least significant first, as deflate packs them. put() may add up to 56 bits in all
// before flush(), which stores a whole word without a branch (the output has 8 bytes of slack).
class BitWriter {
 public:
  explicit BitWriter(uint8_t* out) : out_(out) {}
  void put(uint64_t value, int count) {
    bits_ |= value << count_;
    count_ += count;
  }
  void flush() {
    std::memcpy(out_, &bits_, 8);
    const int bytes = count_ >> 3;
    out_ += bytes;
    bits_ = bytes == 8 ? 0 : bits_ >> (8 * bytes);
    count_ &= 7;
  }
  void write(uint64_t value, int count) {  // count <= 56
    put(value, count);
    flush();
  }
  uint8_t* finish() {  // to the byte boundary
    flush();
    if (count_ > 0) *out_++ = static_cast<uint8_t>(bits_);
    return out_;
  }

 private:
  uint8_t* out_;
  uint64_t bits_ = 0;
  int count_ = 0;
};

// Code lengths of an optimal prefix code of `freq`, none longer than `max_bits`; zero for unused
// symbols, and at least two symbols get one (a single-code tree is incomplete). Ties break by symbol,
// so the lengths depend on the frequencies alone.
void huffman_lengths(const uint32_t* freq, int symbols, int max_bits, uint8_t* lengths) {
  std::fill(lengths, lengths + symbols, uint8_t{0});
  std::vector<std::pair<uint64_t, int>> leaves;  // (weight, symbol), ascending
  for (int s = 0; s < symbols; ++s)
    if (freq[s] > 0) leaves.emplace_back(freq[s], s);
  for (int s = 0; leaves.size() < 2; ++s)
    if (freq[s] == 0) leaves.emplace_back(1, s);
  std::sort(leaves.begin(), leaves.end());
  const int n = static_cast<int>(leaves.size());

  // Two queues (leaves, then the merged nodes in the order made): the two lightest are always in front.
  std::vector<uint64_t> weight(2 * n - 1);
  std::vector<int> parent(2 * n - 1, 0), depth(2 * n - 1, 0);
  for (int i = 0; i < n; ++i) weight[i] = leaves[i].first;
  int leaf = 0, merged = n;
  for (int next = n; next < 2 * n - 1; ++next) {
    int pair[2];
    for (int& p : pair)
      p = leaf < n && (merged >= next || weight[leaf] <= weight[merged]) ? leaf++ : merged++;
    weight[next] = weight[pair[0]] + weight[pair[1]];
    parent[pair[0]] = parent[pair[1]] = next;
  }
  for (int i = 2 * n - 3; i >= 0; --i) depth[i] = depth[parent[i]] + 1;

  // Clamp deeper codes to max_bits, then lengthen codes until the Kraft sum is one again (miniz's way).
  std::vector<int> count(std::max(max_bits, *std::max_element(depth.begin(), depth.begin() + n)) + 1, 0);
  for (int i = 0; i < n; ++i) ++count[depth[i]];
  for (size_t d = max_bits + 1; d < count.size(); ++d) count[max_bits] += count[d];
  uint64_t kraft = 0;
  for (int d = 1; d <= max_bits; ++d) kraft += static_cast<uint64_t>(count[d]) << (max_bits - d);
  while (kraft > (uint64_t{1} << max_bits)) {
    --count[max_bits];
    for (int d = max_bits - 1; d > 0; --d)
      if (count[d] > 0) {
        --count[d];
        count[d + 1] += 2;
        break;
      }
    --kraft;
  }
  // The lightest symbols get the longest codes.
  int i = 0;
  for (int d = max_bits; d >= 1; --d)
    for (int k = 0; k < count[d]; ++k) lengths[leaves[i++].second] = static_cast<uint8_t>(d);
}

// Canonical codes of `lengths` (RFC 1951, 3.2.2), bit-reversed for BitWriter.
void canonical_codes(const uint8_t* lengths, int symbols, uint16_t* codes) {
  std::array<uint16_t, 16> count{}, next{};
  for (int s = 0; s < symbols; ++s) ++count[lengths[s]];
  count[0] = 0;
  for (int d = 1; d < 16; ++d) next[d] = static_cast<uint16_t>((next[d - 1] + count[d - 1]) << 1);
  for (int s = 0; s < symbols; ++s) {
    const int len = lengths[s];
    if (len == 0) continue;
    uint32_t code = next[len]++, reversed = 0;
    for (int b = 0; b < len; ++b) reversed |= ((code >> b) & 1u) << (len - 1 - b);
    codes[s] = static_cast<uint16_t>(reversed);
  }
}

// A prefix code of `freq`: its lengths, then its canonical codes.
void prefix_code(const uint32_t* freq, int symbols, int max_bits, uint8_t* lengths, uint16_t* codes) {
  huffman_lengths(freq, symbols, max_bits, lengths);
  canonical_codes(lengths, symbols, codes);
}

struct Code {
  std::array<uint8_t, kLitLenSymbols> litlen_lengths{};
  std::array<uint16_t, kLitLenSymbols> litlen_codes{};
  std::array<uint8_t, kDistSymbols> dist_lengths{};
  std::array<uint16_t, kDistSymbols> dist_codes{};
};

// The block header: BFINAL, BTYPE 2 and both trees, run-length coded (RFC 1951, 3.2.7).
void write_header(BitWriter& out, const Code& code, bool final) {
  int hlit = kLitLenSymbols, hdist = kDistSymbols;
  while (hlit > 257 && code.litlen_lengths[hlit - 1] == 0) --hlit;
  while (hdist > 1 && code.dist_lengths[hdist - 1] == 0) --hdist;
  std::vector<uint8_t> sequence(code.litlen_lengths.begin(), code.litlen_lengths.begin() + hlit);
  sequence.insert(sequence.end(), code.dist_lengths.begin(), code.dist_lengths.begin() + hdist);

  std::vector<std::pair<uint8_t, uint8_t>> tokens;  // (code length symbol, its extra bits' value)
  for (size_t i = 0; i < sequence.size();) {
    const uint8_t v = sequence[i];
    size_t run = 1;
    while (i + run < sequence.size() && sequence[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      for (; run >= 11; run -= std::min<size_t>(run, 138))
        tokens.emplace_back(18, static_cast<uint8_t>(std::min<size_t>(run, 138) - 11));
      if (run >= 3) tokens.emplace_back(17, static_cast<uint8_t>(run - 3)), run = 0;
    } else {
      tokens.emplace_back(v, 0), --run;
      for (; run >= 3; run -= std::min<size_t>(run, 6))
        tokens.emplace_back(16, static_cast<uint8_t>(std::min<size_t>(run, 6) - 3));
    }
    for (; run > 0; --run) tokens.emplace_back(v, 0);
  }
  std::array<uint32_t, kCodeLengthSymbols> freq{};
  for (const auto& [symbol, extra] : tokens) ++freq[symbol];
  std::array<uint8_t, kCodeLengthSymbols> lengths{};
  std::array<uint16_t, kCodeLengthSymbols> codes{};
  prefix_code(freq.data(), kCodeLengthSymbols, 7, lengths.data(), codes.data());
  int hclen = kCodeLengthSymbols;
  while (hclen > 4 && lengths[kCodeLengthOrder[hclen - 1]] == 0) --hclen;

  out.write(final ? 1 : 0, 1);
  out.write(2, 2);
  out.write(hlit - 257, 5);
  out.write(hdist - 1, 5);
  out.write(hclen - 4, 4);
  for (int k = 0; k < hclen; ++k) out.write(lengths[kCodeLengthOrder[k]], 3);
  for (const auto& [symbol, extra] : tokens) {
    out.write(codes[symbol], lengths[symbol]);
    if (symbol == 16) out.write(extra, 2);
    if (symbol == 17) out.write(extra, 3);
    if (symbol == 18) out.write(extra, 7);
  }
}

}  // namespace

std::vector<uint8_t> zlib_compress_runs(std::span<const uint8_t> data, size_t distance) {
  MAPSIM_CHECK(distance >= 1 && distance <= 32768);
  const auto& lengths_of = length_codes();
  size_t dist_code = 0;
  while (dist_code + 1 < kDistBase.size() && kDistBase[dist_code + 1] <= distance) ++dist_code;
  const uint32_t dist_extra = static_cast<uint32_t>(distance - kDistBase[dist_code]);

  // A literal costs at most 15 bits, a block header under 400 bytes, flush() 8 bytes of slack. Both buffers
  // are kept per thread: fresh ones of this size cost a page fault every 4 KiB.
  const size_t bound = 2 + data.size() * 2 + (data.size() / kBlockInput + 1) * 400 + 4 + 8;
  thread_local std::vector<uint8_t> scratch;
  thread_local std::vector<uint16_t> tokens;  // literal byte, or 256 + match length
  if (scratch.size() < bound) scratch.resize(bound);
  if (tokens.size() < kBlockInput) tokens.resize(kBlockInput);
  scratch[0] = 0x78, scratch[1] = 0x01;  // deflate, 32 KiB window, "fastest"
  BitWriter bits(scratch.data() + 2);
  const uint8_t* p = data.data();
  const size_t n = data.size();
  size_t i = 0;
  do {
    const size_t end = std::min(n, i + kBlockInput);
    std::array<uint32_t, kLitLenSymbols> litlen_freq{};
    // Four literal tables, used in turn: a run of one byte value would otherwise wait on one counter.
    std::array<std::array<uint32_t, 256>, 4> literal_freq{};
    uint32_t matches = 0;
    uint16_t* token = tokens.data();
    while (i < end) {
      if (i >= distance && i + 8 <= end) {
        // Eight bytes against the eight a distance back: the first k <= 4 with four equal bytes from
        // k on starts a match; the bytes before it are literals.
        const uint64_t x = load64(p + i) ^ load64(p + i - distance);
        const uint64_t zero = ~(((x & kLow7) + kLow7) | x | kLow7);  // the top bit of each zero byte
        const uint64_t run4 = zero & (zero >> 8) & (zero >> 16) & (zero >> 24);
        const size_t literals = run4 ? static_cast<size_t>(__builtin_ctzll(run4)) / 8 : 5;
        for (size_t k = 0; k < literals; ++k) {
          ++literal_freq[k & 3][p[i + k]];
          *token++ = p[i + k];
        }
        i += literals;
        if (!run4) continue;
      } else if (i < distance || i + kMinMatch > end || load32(p + i) != load32(p + i - distance)) {
        ++literal_freq[0][p[i]];
        *token++ = p[i++];
        continue;
      }
      const size_t limit = std::min(kMaxMatch, end - i);
      size_t len = kMinMatch;
      for (; len + 8 <= limit; len += 8)
        if (const uint64_t x = load64(p + i + len) ^ load64(p + i + len - distance)) {
          len += static_cast<size_t>(__builtin_ctzll(x)) / 8;
          break;
        }
      if (len + 8 > limit)
        while (len < limit && p[i + len] == p[i + len - distance]) ++len;
      ++litlen_freq[257 + lengths_of[len].code];
      ++matches;
      *token++ = static_cast<uint16_t>(256 + len);
      i += len;
    }
    for (int b = 0; b < 256; ++b)
      litlen_freq[b] = literal_freq[0][b] + literal_freq[1][b] + literal_freq[2][b] + literal_freq[3][b];
    litlen_freq[kEndOfBlock] = 1;

    Code code;
    prefix_code(litlen_freq.data(), kLitLenSymbols, 15, code.litlen_lengths.data(), code.litlen_codes.data());
    std::array<uint32_t, kDistSymbols> dist_freq{};
    dist_freq[dist_code] = matches;
    prefix_code(dist_freq.data(), kDistSymbols, 15, code.dist_lengths.data(), code.dist_codes.data());
    write_header(bits, code, i == n);

    // Each token's bits and their count: a literal's code, or a match's length code, its extra bits
    // and the one distance's code with its extra bits (at most 48 bits).
    std::array<uint64_t, 256 + kMaxMatch + 1> token_bits{};
    std::array<uint8_t, 256 + kMaxMatch + 1> token_count{};
    for (int t = 0; t < 256; ++t)
      token_bits[t] = code.litlen_codes[t], token_count[t] = code.litlen_lengths[t];
    const uint64_t dist_bits =
        code.dist_codes[dist_code] | (uint64_t{dist_extra} << code.dist_lengths[dist_code]);
    const int dist_count = code.dist_lengths[dist_code] + kDistExtra[dist_code];
    for (size_t len = kMinMatch; len <= kMaxMatch; ++len) {
      const LengthCode& l = lengths_of[len];
      const int symbol = 257 + l.code;
      const int length_count = code.litlen_lengths[symbol] + l.extra_bits;
      token_bits[256 + len] = code.litlen_codes[symbol] | (uint64_t{l.extra} << code.litlen_lengths[symbol]) |
                              (dist_bits << length_count);
      token_count[256 + len] = static_cast<uint8_t>(length_count + dist_count);
    }
    for (const uint16_t* t = tokens.data(); t != token; ++t) bits.write(token_bits[*t], token_count[*t]);
    bits.write(code.litlen_codes[kEndOfBlock], code.litlen_lengths[kEndOfBlock]);
  } while (i < n);
  uint8_t* end = bits.finish();
  const uint32_t adler = libdeflate_adler32(1, data.data(), data.size());
  for (int shift = 24; shift >= 0; shift -= 8) *end++ = static_cast<uint8_t>(adler >> shift);
  return {scratch.data(), end};
}

}  // namespace mapsim
