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
