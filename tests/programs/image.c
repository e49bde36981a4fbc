/* image: pixel rectangles. A 64x64 image made in the program is drawn with
   glDrawPixels at the lower left corner, and once more magnified with
   glPixelZoom. Dragging with the left button copies the lower-left 64x64
   pixels of the window to the mouse position with glCopyPixels, at the
   current zoom; 'z' / 'Z' zoom in / out, 'r' resets the zoom, 'f' flips the
   copies upside down (a negative y zoom), 'c' clears the copies. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define IMAGE_SIZE 64
static GLubyte image[IMAGE_SIZE][IMAGE_SIZE][3];
static GLfloat zoom = 1.0f;
static int flip = 0;
static int height = 1;

/* colour rings around the centre, over a faint checkerboard */
static void makeImage(void)
{
    int i, j;
    for (i = 0; i < IMAGE_SIZE; i++) {
        for (j = 0; j < IMAGE_SIZE; j++) {
            int dx = j - IMAGE_SIZE / 2, dy = i - IMAGE_SIZE / 2;
            int ring = (dx * dx + dy * dy) / 64;
            int check = ((i & 8) == 0) ^ ((j & 8) == 0);
            image[i][j][0] = (GLubyte)(ring % 3 == 0 ? 230 : 40 + 40 * check);
            image[i][j][1] = (GLubyte)(ring % 3 == 1 ? 230 : 40 + 40 * check);
            image[i][j][2] = (GLubyte)(ring % 3 == 2 ? 230 : 40 + 40 * check);
        }
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(0, 0);
    glDrawPixels(IMAGE_SIZE, IMAGE_SIZE, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.5f, 0.75f);
    glRasterPos2i(80, 0);
    glDrawPixels(IMAGE_SIZE, IMAGE_SIZE, GL_RGB, GL_UNSIGNED_BYTE, image);
    glFlush();
}

static void copyTo(int x, int y)
{
    GLint screenY = height - y;
    glRasterPos2i(x, screenY);
    glPixelZoom(zoom, flip ? -zoom : zoom);
    glCopyPixels(0, 0, IMAGE_SIZE, IMAGE_SIZE, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    glFlush();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) copyTo(x, y);
}

static void motion(int x, int y)
{
    copyTo(x, y);
}

static void reshape(int w, int h)
{
    height = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (double)w, 0.0, (double)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'z': zoom += 0.5f; if (zoom > 3.0f) zoom = 3.0f; break;
    case 'Z': zoom -= 0.5f; if (zoom < 0.5f) zoom = 0.5f; break;
    case 'r': zoom = 1.0f; break;
    case 'f': flip = !flip; break;
    case 'c': glutPostRedisplay(); break;
    case 27: exit(0);
    default: return;
    }
    printf("image: zoom %g%s\n", zoom, flip ? ", flipped" : "");
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("image");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
    makeImage();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
