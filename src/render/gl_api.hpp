#pragma once
// The OpenGL 3.3 core entry points the renderer uses, loaded at run time from
// the offscreen context's own proc-address function. Going through a table
// (instead of linking libGL/libOpenGL) lets the OSMesa and EGL backends live
// in one binary without their gl* symbols clashing.

#include <GL/glcorearb.h>

namespace trike::render {

#define TRIKE_GL_FUNCTIONS(X)                                        \
  X(PFNGLGETSTRINGPROC, GetString)                                   \
  X(PFNGLGETERRORPROC, GetError)                                     \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                               \
  X(PFNGLVIEWPORTPROC, Viewport)                                     \
  X(PFNGLSCISSORPROC, Scissor)                                       \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                 \
  X(PFNGLCLEARPROC, Clear)                                           \
  X(PFNGLENABLEPROC, Enable)                                         \
  X(PFNGLDISABLEPROC, Disable)                                       \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                   \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                   \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                   \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                 \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                 \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                               \
  X(PFNGLFINISHPROC, Finish)                                         \
  X(PFNGLGENTEXTURESPROC, GenTextures)                               \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                         \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                               \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                           \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                 \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                           \
  X(PFNGLCREATESHADERPROC, CreateShader)                             \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                             \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                           \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                               \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                     \
  X(PFNGLDELETESHADERPROC, DeleteShader)                             \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                           \
  X(PFNGLATTACHSHADERPROC, AttachShader)                             \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                 \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                               \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                             \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                   \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                           \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                 \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                 \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                   \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                   \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                   \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                   \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                   \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                     \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                       \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                 \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                       \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                 \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                           \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                 \
  X(PFNGLBUFFERDATAPROC, BufferData)                                 \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)               \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)       \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                 \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                       \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)         \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                     \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)               \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                     \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)               \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlApi {
#define TRIKE_GL_DECLARE(type, name) type name = nullptr;
  TRIKE_GL_FUNCTIONS(TRIKE_GL_DECLARE)
#undef TRIKE_GL_DECLARE
};

}  // namespace trike::render
