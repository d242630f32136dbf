// PdfFile: a PDF 1.4 file written object by object, with its cross-reference table and trailer.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "../frontend/file_writer.h"
#include "output_buffer.h"

namespace og::vector {

// Objects are written in any order of their numbers; the byte offset of each is recorded as it
// is written, so the xref table is exact by construction. The page's content is written while it
// is produced (BeginStream/EndStream), with its length as an indirect object, so that the big
// content stream never has to be held in memory.
class PdfFile {
 public:
  // Creates the file and writes the header. Throws og::Error(reason).
  explicit PdfFile(const std::string& path);

  // A new object number (1, 2, …); its object is written later.
  int NewObject();
  // Writes "n 0 obj" and returns the buffer for the object's body; EndObject closes it.
  OutputBuffer& BeginObject(int number);
  void EndObject();
  // A stream object: `dictionary` holds its entries other than /Length.
  void Stream(int number, std::string_view dictionary, std::string_view data);
  // Starts a stream whose data the caller writes to the returned sink (and flushes) before
  // EndStream, which also writes the object `length` with the data's length.
  frontend::ByteSink& BeginStream(int number, int length, std::string_view dictionary);
  void EndStream();
  // Writes the xref table and trailer and closes the file. Throws og::Error(reason).
  void Finish(int catalog);

 private:
  std::size_t Offset() const { return file_.Written() + out_.Size(); }

  frontend::FileWriter file_;
  OutputBuffer out_;
  std::vector<std::size_t> offsets_;  // of objects 1, 2, …
  int stream_length_ = 0;             // object that receives the open stream's length
  std::size_t stream_start_ = 0;
};

}  // namespace og::vector
