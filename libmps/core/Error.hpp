// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Errors that reach the user. An InputError names where the bad input is ("file:line:col"), so
//  every message can be acted on without reading the source.
#include <stdexcept>
#include <string>

namespace mps
{
class Error : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

//- Bad user input (dictionary, particle file, command line): the message starts with its place.
class InputError : public Error
{
public:
    InputError(const std::string& where, const std::string& message)
        : Error(where.empty() ? message : where + ": " + message), where_(where)
    {
    }
    const std::string& where() const { return where_; }

private:
    std::string where_;
};

//- A physical or numerical fault found while running (NaN, PPE divergence, ...).
class RunTimeFault : public Error
{
public:
    using Error::Error;
};
} // namespace mps
