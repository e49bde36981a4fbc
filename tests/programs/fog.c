/* fog: a row of lit teapots running away from the viewer, seen through fog.
   'f' cycles the fog mode GL_EXP -> GL_EXP2 -> GL_LINEAR, 'd'/'D' make the
   fog thicker / thinner (GL_FOG_DENSITY, used by the EXP modes), 'e' moves
   the end of the linear fog closer. The background is the fog colour. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLint fogMode = GL_EXP;
static GLfloat density = 0.12f;
static GLfloat fogEnd = 16.0f;

static void applyFog(void)
{
    glFogi(GL_FOG_MODE, fogMode);
    glFogf(GL_FOG_DENSITY, density);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, fogEnd);
}

static void init(void)
{
    GLfloat lightPos[] = { 0.5f, 1.0f, 3.0f, 0.0f };
    GLfloat fogColor[] = { 0.55f, 0.55f, 0.6f, 1.0f };
    GLfloat spec[] = { 1.0f, 1.0f, 1.0f, 1.0f };

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fogColor);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    applyFog();
    glClearColor(fogColor[0], fogColor[1], fogColor[2], fogColor[3]);
}

/* one teapot at (x, z) with its own diffuse colour */
static void teapot(GLfloat x, GLfloat z, GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat diffuse[4];
    diffuse[0] = r;
    diffuse[1] = g;
    diffuse[2] = b;
    diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glPushMatrix();
    glTranslatef(x, -0.3f, z);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.6);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    teapot(-1.2f, -1.0f, 0.9f, 0.2f, 0.2f);
    teapot(-0.2f, -3.0f, 0.2f, 0.8f, 0.2f);
    teapot(0.8f, -5.0f, 0.2f, 0.3f, 0.9f);
    teapot(1.8f, -7.0f, 0.9f, 0.8f, 0.1f);
    teapot(2.8f, -9.0f, 0.8f, 0.3f, 0.8f);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.8, 6.0, 0.6, 0.0, -3.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'f':
        fogMode = fogMode == GL_EXP ? GL_EXP2 : fogMode == GL_EXP2 ? GL_LINEAR : GL_EXP;
        break;
    case 'd': density *= 1.5f; break;
    case 'D': density /= 1.5f; break;
    case 'e': fogEnd -= 4.0f; break;
    case 27: exit(0);
    default: return;
    }
    applyFog();
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("fog");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
