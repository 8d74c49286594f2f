#pragma once
// Insertion 'from_file': particles read from a CSV table (a packing settled once, by dpmapp or another code),
// so that an expensive fill is made once and reused.
namespace dpm {

class Catalog;

void registerFileInsertion(Catalog& catalog);

}  // namespace dpm
