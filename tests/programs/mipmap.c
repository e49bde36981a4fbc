/* mipmap: a long floor running away from the viewer with a mipmapped
   texture whose six levels (32x32 down to 1x1) each have their own colour,
   uploaded one by one with glTexImage2D: where the floor gets further
   away the colour shows which level the minification picked. Each level
   also has a darker grid, so magnified texels can be seen close up.
   'n' cycles the minification filter: GL_NEAREST_MIPMAP_NEAREST,
   GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR,
   GL_NEAREST (no mipmaps); 'l' lowers the camera. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLubyte levels[6][32 * 32 * 3];
static GLuint tex;
static int filterIndex = 0;
static GLfloat eyeHeight = 1.0f;
static const GLint filters[] = {
    GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST
};

static void makeLevels(void)
{
    static const GLubyte colours[6][3] = {
        { 255, 255, 0 }, { 255, 0, 255 }, { 255, 0, 0 },
        { 0, 255, 0 }, { 0, 0, 255 }, { 255, 255, 255 }
    };
    int level, size, i, j, c;
    for (level = 0, size = 32; level < 6; level++, size /= 2) {
        for (i = 0; i < size; i++) {
            for (j = 0; j < size; j++) {
                GLubyte *p = &levels[level][(i * size + j) * 3];
                int grid = size >= 4 && (i % 4 == 0 || j % 4 == 0);
                for (c = 0; c < 3; c++)
                    p[c] = grid ? (GLubyte)(colours[level][c] / 2) : colours[level][c];
            }
        }
    }
}

static void init(void)
{
    int level, size;
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    makeLevels();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[filterIndex]);
    for (level = 0, size = 32; level < 6; level++, size /= 2)
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, levels[level]);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, eyeHeight, 2.0, 0.0, 0.0, -20.0, 0.0, 1.0, 0.0);
    glBindTexture(GL_TEXTURE_2D, tex);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.0f, 0.0f, 1.0f);
    glTexCoord2f(2.0f, 0.0f); glVertex3f(2.0f, 0.0f, 1.0f);
    glTexCoord2f(2.0f, 60.0f); glVertex3f(2.0f, 0.0f, -120.0f);
    glTexCoord2f(0.0f, 60.0f); glVertex3f(-2.0f, 0.0f, -120.0f);
    glEnd();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (double)w / (double)h, 0.5, 200.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'n':
        filterIndex = (filterIndex + 1) % 5;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[filterIndex]);
        break;
    case 'l': eyeHeight *= 0.5f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 240);
    glutCreateWindow("mipmap");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
