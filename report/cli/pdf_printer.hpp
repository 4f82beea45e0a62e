#pragma once
// report.pdf: report.html printed by headless Chromium (`chromium --headless --print-to-pdf`),
// found at run time. Why Chromium and not Cairo's PDF surface for the figures with a document
// engine for the rest: the PDF is then the same document as the HTML, laid out by the same CSS
// (its print stylesheet: A4, contents, page breaks, captions kept with figures), with one
// renderer to maintain instead of a second layout of every table and prose block; the figures
// stay vector (Chromium prints SVG images as vector paths). The cost is a large program the
// report does not build: it is looked up on PATH and its absence is a clear error.
#include <filesystem>
#include <string>

namespace rotor::cli {

// The headless browser used for --pdf: the program the environment variable ROTOR_CHROMIUM names
// when it is set and not empty (an executable file, else rotor::InputError), else the first of
// chromium, chromium-browser, google-chrome,
// google-chrome-stable found on PATH (an executable regular file). Throws rotor::InputError (exit
// code 2) naming them when none is, so the command fails before any solving and writes nothing.
std::filesystem::path find_chromium();

// Prints `html` (a file, read with its relative links) and returns the PDF: A4 portrait with the
// page's own margins and no browser header or footer (which would print the date and the file
// path), within `timeout_seconds`. Chromium runs with a fresh profile in a temporary folder and no
// network services; its log is kept for the error message. The PDF is then made byte-identical
// on rerun: Chromium writes the print time as /CreationDate and /ModDate, and DOM node numbers
// as table cell ids; normalize_pdf overwrites them in place. Throws std::runtime_error (exit code
// 1) when Chromium fails, times out (its process group is then killed) or writes no PDF.
std::string print_pdf(const std::filesystem::path& chromium,
                      const std::filesystem::path& html,
                      int timeout_seconds = 180);

// The bytes of a PDF with every /CreationDate and /ModDate string set to D:19700101000000 (and
// any further digits 0), every /ID array's hex strings set to zeros, and the tagged PDF's table
// cell ids "(nodeNNNNNNNN)" (Chromium's DOM node numbers) renumbered by first appearance: each
// at its own length, so the cross-reference offsets stay right (print_pdf's normalisation;
// exposed for its test).
std::string normalize_pdf(std::string pdf);

}  // namespace rotor::cli
