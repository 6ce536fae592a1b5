// The fuzz targets' shared parts. Mutations of a seed input: bytes flipped, tokens of
// the format inserted, ranges deleted, lines repeated, numbers replaced by
// extreme ones.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace fuzz
{

inline std::string mutate(std::string text,
  const std::vector<std::string>& tokens,
  std::mt19937_64& random)
{
  std::uniform_int_distribution<int> count(1, 8);
  const int n = count(random);
  for (int m = 0; m < n; ++m)
  {
    const std::size_t size = text.size();
    std::uniform_int_distribution<std::size_t> at(0, size);
    switch (std::uniform_int_distribution<int>(0, 4)(random))
    {
      case 0: // flip a byte
        if (size > 0)
        {
          text[at(random) % size] ^= static_cast<char>(1 << (random() % 8));
        }
        break;
      case 1: // insert a token
        text.insert(at(random), tokens[random() % tokens.size()]);
        break;
      case 2: // delete a range
        if (size > 0)
        {
          const std::size_t from = at(random) % size;
          text.erase(from, std::uniform_int_distribution<std::size_t>(1, 16)(random));
        }
        break;
      case 3: // repeat a line
      {
        const std::size_t from = text.rfind('\n', at(random));
        const std::size_t begin = from == std::string::npos ? 0 : from + 1;
        const std::size_t end = text.find('\n', begin);
        const std::string line =
          text.substr(begin, (end == std::string::npos ? text.size() : end + 1) - begin);
        text.insert(begin, line);
        break;
      }
      default: // replace a number by an extreme one
      {
        const std::size_t digit = text.find_first_of("0123456789", at(random));
        if (digit != std::string::npos)
        {
          const char* extreme[] = { "1e300", "-1e300", "nan", "0", "-0", "4294967297", "1e-300" };
          text.replace(digit, 1, extreme[random() % 7]);
        }
        break;
      }
    }
  }
  return text;
}

// The command line of a fuzz target: [--seconds S] [--seed N] and corpus files
// or folders; returns the corpus files, sorted.
inline std::vector<std::string> arguments(int argc,
  char* argv[],
  double& seconds,
  std::uint64_t& seed)
{
  std::vector<std::string> corpus;
  for (int a = 1; a < argc; ++a)
  {
    if (std::strcmp(argv[a], "--seconds") == 0 && a + 1 < argc)
    {
      seconds = std::atof(argv[++a]);
    }
    else if (std::strcmp(argv[a], "--seed") == 0 && a + 1 < argc)
    {
      seed = std::strtoull(argv[++a], nullptr, 10);
    }
    else if (std::filesystem::is_directory(argv[a]))
    {
      for (const auto& entry : std::filesystem::directory_iterator(argv[a]))
      {
        corpus.push_back(entry.path().string());
      }
    }
    else
    {
      corpus.push_back(argv[a]);
    }
  }
  std::sort(corpus.begin(), corpus.end());
  return corpus;
}

} // namespace fuzz
