/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 The scour project
-------------------------------------------------------------------------------
License
    This file is part of scour's OpenFOAM coupling, built on OpenFOAM.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any later
    version.

    It is distributed in the hope that it will be useful, but WITHOUT ANY
    WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS
    FOR A PARTICULAR PURPOSE.  See the GNU General Public License for more
    details.

    You should have received a copy of the GNU General Public License along
    with it.  If not, see <http://www.gnu.org/licenses/>.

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
