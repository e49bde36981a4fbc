/* checker: a procedural checkerboard texture (64x64 RGBA, made in the
   program) on two squares: one facing the viewer, one turned away in
   perspective with the texture repeated twice. 'f' switches the filters
   between GL_NEAREST and GL_LINEAR, 'w' the wrap mode between GL_REPEAT and
   GL_CLAMP, 'e' the texture environment between GL_DECAL and GL_MODULATE
   (with a colour gradient under the texture). */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define CHECK_SIZE 64
static GLubyte checkImage[CHECK_SIZE][CHECK_SIZE][4];
static GLuint texName;
static int linear = 0, clampWrap = 0, modulate = 0;

/* 8x8-texel squares, white and red, with a thin blue line every 32 texels */
static void makeCheckImage(void)
{
    int i, j;
    for (i = 0; i < CHECK_SIZE; i++) {
        for (j = 0; j < CHECK_SIZE; j++) {
            int white = ((i & 8) == 0) ^ ((j & 8) == 0);
            checkImage[i][j][0] = 255;
            checkImage[i][j][1] = white ? 255 : 40;
            checkImage[i][j][2] = white ? 255 : 40;
            if (i % 32 == 0 || j % 32 == 0) {
                checkImage[i][j][0] = 0;
                checkImage[i][j][1] = 0;
                checkImage[i][j][2] = 255;
            }
            checkImage[i][j][3] = 255;
        }
    }
}

static void setParameters(void)
{
    GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    GLint wrap = clampWrap ? GL_CLAMP : GL_REPEAT;
    glBindTexture(GL_TEXTURE_2D, texName);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modulate ? GL_MODULATE : GL_DECAL);
}

static void init(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);

    makeCheckImage();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &texName);
    glBindTexture(GL_TEXTURE_2D, texName);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK_SIZE, CHECK_SIZE, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, checkImage);
    setParameters();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texName);

    /* facing the viewer, the texture once */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 0.2f);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.2f, -1.0f, 0.0f);
    glColor3f(0.2f, 1.0f, 1.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(-0.2f, -1.0f, 0.0f);
    glColor3f(1.0f, 0.2f, 1.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex3f(-0.2f, 1.0f, 0.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex3f(-2.2f, 1.0f, 0.0f);
    glEnd();

    /* turned away, the texture twice in each direction */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(0.2f, -1.0f, 0.0f);
    glTexCoord2f(2.0f, 0.0f); glVertex3f(1.61f, -1.0f, -1.41f);
    glColor3f(0.3f, 0.6f, 1.0f);
    glTexCoord2f(2.0f, 2.0f); glVertex3f(1.61f, 1.0f, -1.41f);
    glTexCoord2f(0.0f, 2.0f); glVertex3f(0.2f, 1.0f, 0.0f);
    glEnd();

    glDisable(GL_TEXTURE_2D);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (double)w / (double)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.4f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'f': linear = !linear; break;
    case 'w': clampWrap = !clampWrap; break;
    case 'e': modulate = !modulate; break;
    case 27: exit(0);
    default: return;
    }
    setParameters();
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("checker");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
