// Reading an input file whole: the one way the model and the CLI read
// scenario files and graph files.
#ifndef DPMSR_MODEL_TEXT_FILE_H_
#define DPMSR_MODEL_TEXT_FILE_H_

#include <string>

namespace dpmsr {

// The text of the file at `path`, or of standard input for "-". Throws
// InputError naming `path` as the field, with the system's reason ("cannot
// read: No such file or directory"), when it cannot be opened or read.
std::string ReadTextFile(const std::string& path);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_TEXT_FILE_H_
