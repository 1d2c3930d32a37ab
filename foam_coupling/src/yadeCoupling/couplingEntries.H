/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Description
    Reading couplingProperties entries with the coupling's own errors: a
    value outside its range, or a name that is not one of the valid ones,
    stops the run with the entry, the value and what is allowed.

SourceFiles
    couplingEntries.C

\*---------------------------------------------------------------------------*/

#ifndef yadeCouplingEntries_H
#define yadeCouplingEntries_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{
namespace yade
{

//- The scalar entry key, refused outside [lo, hi] ("(" / ")" when open)
scalar boundedEntry
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi,
    bool openLo,
    bool openHi
);

//- The index of dict's word entry key in names, or a FatalIOError listing them
label selectByName
(
    const dictionary& dict,
    const word& key,
    const wordList& names
);

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
