// SPDX-License-Identifier: GPL-3.0-or-later
//- "Did you mean" suggestions: the valid word nearest to a misspelt one by edit distance.
#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace mps
{
namespace
{
std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t above = row[j];
            const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}
} // namespace

std::string nearestWord(const std::string& word, const std::vector<std::string>& words)
{
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const auto& candidate : words)
    {
        const std::size_t d = editDistance(word, candidate);
        if (d < bestDistance)
        {
            best = candidate;
            bestDistance = d;
        }
    }
    return best;
}

std::string joinWords(const std::vector<std::string>& words)
{
    std::string text;
    for (const auto& w : words)
    {
        text += (text.empty() ? "" : " ") + w;
    }
    return text;
}
} // namespace mps
