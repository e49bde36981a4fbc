// The texture objects of one context: named objects, the default object of each
// target (name 0), and the proxy objects glTexImage(GL_PROXY_TEXTURE_*) fills.
// Objects live behind shared_ptr so their addresses stay stable while the map
// changes (the draw path holds a pointer until the next state change).
#pragma once

#include <GL/gl.h>

#include <map>
#include <memory>

#include "texture/texture_object.hpp"

namespace fgl::tex {

class TextureStore {
 public:
  TextureStore() {
    default1D_->target = GL_TEXTURE_1D;
    default2D_->target = GL_TEXTURE_2D;
    proxy1D_->target = GL_PROXY_TEXTURE_1D;
    proxy2D_->target = GL_PROXY_TEXTURE_2D;
  }

  // The reference's glGenTextures: a block after the largest name ever used
  // (hash.c _mesa_HashFindFreeKeyBlock, "the quick solution"; names are not
  // reused), each inserted at once as an object without a target.
  GLuint reserveBlock(GLsizei n) {
    const GLuint first = maxName_ + 1;
    for (GLsizei i = 0; i < n; ++i) insert(first + static_cast<GLuint>(i));
    return first;
  }
  TextureObject* find(GLuint name) {
    const auto it = objects_.find(name);
    return it == objects_.end() ? nullptr : it->second.get();
  }
  TextureObject* insert(GLuint name) {
    auto& slot = objects_[name];
    if (!slot) {
      slot = std::make_shared<TextureObject>();
      slot->name = name;
    }
    if (name > maxName_) maxName_ = name;
    return slot.get();
  }
  void erase(GLuint name) { objects_.erase(name); }

  TextureObject& defaultObject(GLenum target) { return target == GL_TEXTURE_1D ? *default1D_ : *default2D_; }
  TextureObject& proxy(GLenum target) { return target == GL_PROXY_TEXTURE_1D ? *proxy1D_ : *proxy2D_; }
  // The object bound to `target` (GL_TEXTURE_1D/2D) given its binding name.
  TextureObject& bound(GLenum target, GLuint name) {
    TextureObject* o = name ? find(name) : nullptr;
    return o ? *o : defaultObject(target);
  }

 private:
  std::map<GLuint, std::shared_ptr<TextureObject>> objects_;
  std::shared_ptr<TextureObject> default1D_ = std::make_shared<TextureObject>();
  std::shared_ptr<TextureObject> default2D_ = std::make_shared<TextureObject>();
  std::shared_ptr<TextureObject> proxy1D_ = std::make_shared<TextureObject>();
  std::shared_ptr<TextureObject> proxy2D_ = std::make_shared<TextureObject>();
  GLuint maxName_ = 0;
};

}  // namespace fgl::tex
