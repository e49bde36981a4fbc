/* texbind: two texture objects made once (glGenTextures / glBindTexture):
   a checkerboard with GL_NEAREST and a set of diagonal stripes with
   GL_LINEAR, each with its own parameters kept in the object. Each square
   binds its own texture. 's' swaps which square gets which object, 'u'
   replaces a corner of the checkerboard with glTexSubImage2D, 'd' deletes
   the stripes object and makes it again with other colours. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define SIZE 32
static GLubyte checker[SIZE][SIZE][4];
static GLubyte stripes[SIZE][SIZE][4];
static GLubyte patch[8][8][4];
static GLuint texNames[2];
static int swapped = 0;
static int stripeTone = 0;

static void makeImages(void)
{
    int i, j;
    for (i = 0; i < SIZE; i++) {
        for (j = 0; j < SIZE; j++) {
            GLubyte c = (GLubyte)((((i & 4) == 0) ^ ((j & 4) == 0)) ? 255 : 0);
            checker[i][j][0] = c;
            checker[i][j][1] = c;
            checker[i][j][2] = c;
            checker[i][j][3] = 255;
        }
    }
    for (i = 0; i < 8; i++) {
        for (j = 0; j < 8; j++) {
            patch[i][j][0] = 0;
            patch[i][j][1] = (GLubyte)(i * 32);
            patch[i][j][2] = (GLubyte)(j * 32);
            patch[i][j][3] = 255;
        }
    }
}

static void makeStripes(void)
{
    int i, j;
    for (i = 0; i < SIZE; i++) {
        for (j = 0; j < SIZE; j++) {
            int on = ((i + j) / 4) % 2;
            stripes[i][j][0] = (GLubyte)(on ? 255 : (stripeTone ? 0 : 30));
            stripes[i][j][1] = (GLubyte)(on ? (stripeTone ? 200 : 120) : 30);
            stripes[i][j][2] = (GLubyte)(on ? 0 : (stripeTone ? 255 : 90));
            stripes[i][j][3] = 255;
        }
    }
    glBindTexture(GL_TEXTURE_2D, texNames[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
}

static void init(void)
{
    glClearColor(0.2f, 0.2f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    makeImages();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, texNames);

    glBindTexture(GL_TEXTURE_2D, texNames[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);

    makeStripes();
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void square(GLuint tex, GLfloat x0, GLfloat angle)
{
    glPushMatrix();
    glTranslatef(x0, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glBindTexture(GL_TEXTURE_2D, tex);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-0.9f, -0.9f, 0.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(0.9f, -0.9f, 0.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex3f(0.9f, 0.9f, 0.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex3f(-0.9f, 0.9f, 0.0f);
    glEnd();
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    square(texNames[swapped ? 1 : 0], -1.0f, 20.0f);
    square(texNames[swapped ? 0 : 1], 1.0f, -35.0f);
    glDisable(GL_TEXTURE_2D);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / (double)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 's': swapped = !swapped; break;
    case 'u':
        glBindTexture(GL_TEXTURE_2D, texNames[0]);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 20, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, patch);
        break;
    case 'd':
        glDeleteTextures(1, &texNames[1]);
        glGenTextures(1, &texNames[1]);
        stripeTone = !stripeTone;
        makeStripes();
        break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 200);
    glutCreateWindow("texbind");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
