/* dof: depth of field with the accumulation buffer. Five lit teapots stand
   at different distances. The scene is drawn eight times, each time from an
   eye moved a little on a small disc (the lens) while the view frustum is
   sheared so that the plane at the focus distance stays fixed on screen:
   objects on that plane are sharp, nearer and further ones are blurred by
   the averaging (glAccum). 'f' moves the focus to the next teapot, 'a'
   changes the aperture (the size of the eye's disc). */
#include <stdlib.h>
#include <math.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define PASSES 8
static int focusIndex = 2;
static GLfloat aperture = 0.15f;
static const GLfloat teapotZ[5] = { -3.5f, -4.5f, -5.5f, -6.5f, -7.5f };
static GLuint teapotList;

/* a perspective frustum seen from an eye moved by (eyeDx, eyeDy) in the
   plane of the lens, sheared so that the plane at distance focus is kept */
static void lensFrustum(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar,
                        GLdouble eyeDx, GLdouble eyeDy, GLdouble focus)
{
    GLdouble top = zNear * tan(fovy * 3.14159265358979323846 / 360.0);
    GLdouble right = top * aspect;
    GLdouble shiftX = eyeDx * zNear / focus;
    GLdouble shiftY = eyeDy * zNear / focus;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right - shiftX, right - shiftX, -top - shiftY, top - shiftY, zNear, zFar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-eyeDx, -eyeDy, 0.0);
}

static void init(void)
{
    GLfloat position[] = { 0.0f, 3.0f, 3.0f, 0.0f };
    GLfloat spec[] = { 0.8f, 0.8f, 0.8f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.05f, 0.05f, 0.1f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);

    /* the teapot is compiled once, as it is drawn 40 times a frame */
    teapotList = glGenLists(1);
    glNewList(teapotList, GL_COMPILE);
    glutSolidTeapot(0.5);
    glEndList();
}

static void teapot(GLfloat x, GLfloat z, GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat c[4];
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glPushMatrix();
    glTranslatef(x, -0.2f, z);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glCallList(teapotList);
    glPopMatrix();
}

static void display(void)
{
    GLint viewport[4];
    int i;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < PASSES; i++) {
        /* eight points on a circle of radius aperture */
        double a = 2.0 * 3.14159265358979323846 * i / PASSES;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        lensFrustum(40.0, (GLdouble)viewport[2] / (GLdouble)viewport[3], 1.0, 15.0,
                    aperture * cos(a), aperture * sin(a), -teapotZ[focusIndex]);
        teapot(-1.2f, teapotZ[0], 0.9f, 0.3f, 0.2f);
        teapot(-0.75f, teapotZ[1], 0.9f, 0.8f, 0.2f);
        teapot(0.0f, teapotZ[2], 0.3f, 0.9f, 0.3f);
        teapot(1.1f, teapotZ[3], 0.2f, 0.5f, 0.9f);
        teapot(2.5f, teapotZ[4], 0.8f, 0.3f, 0.9f);
        glAccum(GL_ACCUM, 1.0f / PASSES);
    }
    glAccum(GL_RETURN, 1.0f);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'f': focusIndex = (focusIndex + 1) % 5; break;
    case 'a': aperture = aperture > 0.1f ? 0.05f : 0.15f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(320, 200);
    glutCreateWindow("dof");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
