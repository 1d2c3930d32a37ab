/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "couplingEntries.H"
#include "error.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::yade::boundedEntry
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi,
    bool openLo,
    bool openHi
)
{
    const scalar v = dict.get<scalar>(key);
    if ((openLo ? v <= lo : v < lo) || (openHi ? v >= hi : v > hi))
    {
        FatalIOErrorInFunction(dict)
            << key << " = " << v << " is outside the allowed range "
            << (openLo ? "(" : "[") << lo << ", " << hi << (openHi ? ")" : "]")
            << exit(FatalIOError);
    }
    return v;
}


Foam::label Foam::yade::selectByName
(
    const dictionary& dict,
    const word& key,
    const wordList& names
)
{
    const word name(dict.get<word>(key));
    const label k = names.find(name);
    if (k < 0)
    {
        FatalIOErrorInFunction(dict)
            << key << " " << name << " is not known; valid: " << names
            << exit(FatalIOError);
    }
    return k;
}

// ************************************************************************* //
