#include "pdf_file.h"

#include <charconv>

#include "og/core/error.h"

namespace og::vector {

PdfFile::PdfFile(const std::string& path) : file_(path), out_(&file_) {
  // The comment of four bytes above 127 tells transfer programs that the file is binary.
  out_ << "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
}

int PdfFile::NewObject() {
  offsets_.push_back(0);
  return static_cast<int>(offsets_.size());
}

OutputBuffer& PdfFile::BeginObject(int number) {
  offsets_.at(number - 1) = Offset();
  out_.Integer(number) << " 0 obj\n";
  return out_;
}

void PdfFile::EndObject() { out_ << "\nendobj\n"; }

void PdfFile::Stream(int number, std::string_view dictionary, std::string_view data) {
  BeginObject(number) << "<< " << dictionary << (dictionary.empty() ? "" : " ") << "/Length ";
  out_.Integer(static_cast<long long>(data.size())) << " >>\nstream\n" << data << "\nendstream";
  EndObject();
}

frontend::ByteSink& PdfFile::BeginStream(int number, int length, std::string_view dictionary) {
  BeginObject(number) << "<< " << dictionary << (dictionary.empty() ? "" : " ") << "/Length ";
  out_.Integer(length) << " 0 R >>\nstream\n";
  out_.Flush();
  stream_length_ = length;
  stream_start_ = file_.Written();
  return file_;
}

void PdfFile::EndStream() {
  const std::size_t length = file_.Written() - stream_start_;
  out_ << "\nendstream";
  EndObject();
  BeginObject(stream_length_).Integer(static_cast<long long>(length));
  EndObject();
}

void PdfFile::Finish(int catalog) {
  const std::size_t xref = Offset();
  out_ << "xref\n0 ";
  out_.Integer(static_cast<long long>(offsets_.size()) + 1) << "\n0000000000 65535 f \n";
  for (std::size_t offset : offsets_) {
    if (offset == 0) throw Error("PDF object left unwritten");  // would make the xref invalid
    // Every entry is exactly 20 bytes: 10 digits, generation, type, and a two-byte end of line.
    char digits[24];
    const std::size_t count = static_cast<std::size_t>(std::to_chars(digits, digits + sizeof digits, offset).ptr - digits);
    if (count > 10) throw Error("PDF file too large for its xref table");
    out_ << std::string_view("0000000000", 10 - count) << std::string_view(digits, count) << " 00000 n \n";
  }
  out_ << "trailer\n<< /Size ";
  out_.Integer(static_cast<long long>(offsets_.size()) + 1) << " /Root ";
  out_.Integer(catalog) << " 0 R >>\nstartxref\n";
  out_.Integer(static_cast<long long>(xref)) << "\n%%EOF\n";
  out_.Flush();
  file_.Close();
}

}  // namespace og::vector
